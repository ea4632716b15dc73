#!/usr/bin/env bash
# README.md's usage block (section "The `ep1d` command line") is generated: the fenced block right
# after the marker line below must be exactly what `ep1d help --markdown` prints, which the command
# table (verification/cli) generates. The test cli.readme_usage runs the check.
# Usage: ctest/check-readme-usage.sh REPO_ROOT EP1D            exit 1 and a unified diff when they differ
#        ctest/check-readme-usage.sh REPO_ROOT EP1D --update   rewrite the block in README.md
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 REPO_ROOT EP1D [--update]" >&2
  exit 2
fi
root=$1 ep1d=$2 mode=${3:-check}
readme="$root/README.md"
marker='<!-- generated: ep1d help --markdown; rewrite with ctest/check-readme-usage.sh . build/release/ep1d --update -->'
regen="ctest/check-readme-usage.sh . build/release/ep1d --update (after building ep1d)"

generated=$("$ep1d" help --markdown)
if ! grep -qxF -- "$marker" "$readme"; then
  echo "check-readme-usage: $readme has no marker line before its usage block:" >&2
  echo "  $marker" >&2
  exit 1
fi

# The block: from the line after the marker (the opening fence) to the closing fence.
block() {
  awk -v marker="$marker" '
    !found && $0 == marker { found = 1; next }
    found == 1 { print; if ($0 ~ /^```/ && ++fences == 2) exit }' "$readme"
}

if [ "$mode" = --update ]; then
  tmp="$readme.tmp.$$"
  # The text through the environment: awk -v would expand backslash escapes in it.
  EP1D_USAGE="$generated" awk -v marker="$marker" '
    state == 0 { print; if ($0 == marker) { print ENVIRON["EP1D_USAGE"]; state = 1 }; next }
    state == 1 { if ($0 ~ /^```/ && ++fences == 2) state = 2; next }
    { print }' "$readme" >"$tmp"
  mv "$tmp" "$readme"
  echo "check-readme-usage: rewrote the usage block of $readme" >&2
  exit 0
fi

current=$(block)
if [ "$current" != "$generated" ]; then
  line=$(grep -nxF -- "$marker" "$readme" | head -1 | cut -d: -f1)
  echo "check-readme-usage: README.md's usage block (from line $((line + 1))) differs from" \
    "\`ep1d help --markdown\`:" >&2
  diff -u --label "README.md (usage block)" --label "ep1d help --markdown" <(printf '%s\n' "$current") \
    <(printf '%s\n' "$generated") >&2 || true
  echo "regenerate it with: $regen" >&2
  exit 1
fi
echo "check-readme-usage: README.md's usage block is ep1d help --markdown"
