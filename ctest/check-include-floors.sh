#!/usr/bin/env bash
# The include graph has three floors: the CLI (verification/cli) on the harness library
# (verification/harness) on the physics library (solver/). A file may include its own floor and
# the floors below it, never one above:
#   solver/                 no ep1d/harness/ header, no CLI header
#   verification/harness/   no CLI header (verification/cli/*.hpp)
# and inside solver/ the components stack the same way: core, exact (the exact solver on core
# only), riemann (the approximate solvers; src/riemann calls the exact solver for exact-shock and
# the exact adapter), scheme, io (the scene and model JSON, which build scheme objects):
#   core -> core;  exact -> core, exact;  riemann -> core, exact, riemann;
#   scheme -> core, exact, riemann, scheme;  io -> any solver component.
# The build enforces most of this already (each library's include path holds only its own floor
# and those below); this check also catches a relative include that reaches across folders.
# Usage: ctest/check-include-floors.sh [REPO_ROOT]. Exit 1 and one line per offending include.
set -euo pipefail
root="${1:-$(cd "$(dirname "$0")/.." && pwd)}"
cd "$root"

cli_headers=$(cd verification/cli && ls *.hpp 2>/dev/null | tr '\n' '|' | sed 's/|$//')
status=0
report() { echo "include floors: $1 includes $2, a higher floor" >&2; status=1; }

while IFS= read -r line; do
  report "${line%%:*}" "$(echo "${line#*:}" | sed -E 's/.*#include *//')"
done < <(grep -rnE '^\s*#\s*include\s*[<"](ep1d/harness/|.*verification/|\.\./)' solver --include='*.?pp' || true)

if [[ -n "$cli_headers" ]]; then
  while IFS= read -r line; do
    report "${line%%:*}" "$(echo "${line#*:}" | sed -E 's/.*#include *//')"
  done < <(grep -rnE "^\s*#\s*include\s*[<\"](.*/)?($cli_headers)[>\"]" solver verification/harness --include='*.?pp' || true)
fi

# Inside solver/: a component's headers and sources include only the components allowed below.
declare -A allowed=([core]="core" [exact]="core exact" [riemann]="core exact riemann"
                    [scheme]="core exact riemann scheme" [io]="core exact riemann scheme io")
for component in "${!allowed[@]}"; do
  for dir in "solver/include/ep1d/$component" "solver/src/$component"; do
    [[ -d "$dir" ]] || continue
    while IFS= read -r line; do
      target=$(echo "$line" | sed -E 's/.*#\s*include\s*[<"]ep1d\/([a-z_]+)\/.*/\1/')
      if [[ " ${allowed[$component]} " != *" $target "* ]]; then
        report "${line%%:*}" "$(echo "${line#*:}" | sed -E 's/.*#include *//') ($component may include ${allowed[$component]// /, })"
      fi
    done < <(grep -rnE '^\s*#\s*include\s*[<"]ep1d/[a-z_]+/' "$dir" --include='*.?pp' || true)
  done
done

if ((status == 0)); then
  echo "include floors: cli -> harness -> solver (io -> scheme -> riemann -> exact -> core): ok"
fi
exit $status
