#!/usr/bin/env bash
# Instructions per cell-step of the paper's scheme, measured on the whole process under callgrind
#: total Ir of `ep1d run SCENE --cells N` / (N x steps), steps read from the run's JSON.
# The authors' anchor: 5000 (1.15e9 Ir for 400 cells x 573 steps); target 1000, moonshot 500.
#
#   ctest/callgrind-cell-step.sh [--ep1d PATH] [--scene FILE] [--out FILE] [--max IR] [N ...]
#     N ...    cell counts (default 400; 64 and 1600 are quick enough, 6400 takes ~30 min)
#     --out    JSON output (default reports/data/callgrind.json), written atomically
#     --max    exit 1 when a figure exceeds IR (the ctest regression bound: 5000)
# Prints one JSON line per N and writes {"tool", "scene", "git_sha", "valgrind", "points": [...]}.
# Exit status: 0 ok; 1 a figure above --max; 2 bad usage or an unparseable measurement.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ep1d="$root/build/release/ep1d"
scene="$root/verification/scenes/piston.json"
out="$root/reports/data/callgrind.json"
max=""
cells=()
while (($#)); do
  case "$1" in
    --ep1d) ep1d="$2"; shift 2 ;;
    --scene) scene="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --max) max="$2"; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    -*) echo "callgrind-cell-step: unknown option $1" >&2; exit 2 ;;
    *) [[ "$1" =~ ^[1-9][0-9]*$ ]] || { echo "callgrind-cell-step: N must be a positive integer, got '$1'" >&2; exit 2; }
       cells+=("$1"); shift ;;
  esac
done
((${#cells[@]})) || cells=(400)
command -v valgrind >/dev/null || { echo "callgrind-cell-step: valgrind not found (ctest/install-deps.sh)" >&2; exit 2; }
[[ -x "$ep1d" ]] || { echo "callgrind-cell-step: $ep1d is not an executable (build it, or pass --ep1d)" >&2; exit 2; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sha=$(git -C "$root" rev-parse HEAD 2>/dev/null || echo unknown)
dirty=false
[[ -z "$(git -C "$root" status --porcelain --untracked-files=no 2>/dev/null)" ]] || dirty=true
points=()
status=0
for n in "${cells[@]}"; do
  echo "callgrind-cell-step: N = $n (valgrind --tool=callgrind; ~100x slower than native)" >&2
  valgrind --tool=callgrind --callgrind-out-file="$tmp/callgrind.$n" \
    "$ep1d" run "$scene" --cells "$n" --out "$tmp/run.$n.json" 2>"$tmp/valgrind.$n.log" ||
    { cat "$tmp/valgrind.$n.log" >&2; echo "callgrind-cell-step: the run failed" >&2; exit 2; }
  ir=$(sed -n 's/^==[0-9]*== Collected : \([0-9][0-9]*\)$/\1/p' "$tmp/valgrind.$n.log" | tail -1)
  steps=$(grep -o '"steps":[0-9]*' "$tmp/run.$n.json" | head -1 | cut -d: -f2)
  if [[ -z "$ir" || -z "$steps" || "$steps" -eq 0 ]]; then
    cat "$tmp/valgrind.$n.log" >&2
    echo "callgrind-cell-step: could not read the instruction count ('$ir') or the steps ('$steps')" >&2
    exit 2
  fi
  per=$(awk -v ir="$ir" -v n="$n" -v s="$steps" 'BEGIN { printf "%.1f", ir / (n * s) }')
  # Where they go: the top functions (self cost, callgrind_annotate), per cell-step; template
  # arguments elided so the names stay readable.
  top=$(callgrind_annotate "$tmp/callgrind.$n" 2>/dev/null |
    awk -v cs="$((n * steps))" '
      /^-+$/ { dash++; next }
      dash >= 5 && /^ *[0-9,]+ \(/ && count < 8 {
        ir = $1; gsub(",", "", ir)
        name = $0; sub(/^ *[0-9,]+ \([ 0-9.]+%\) +/, "", name); sub(/^[^:]*\?\?\?:/, "", name)
        sub(/ \[[^]]*\]$/, "", name)
        while (gsub(/<[^<>]*>/, "", name)) {}
        sub(/\(.*$/, "", name); sub(/^(void|auto|double) /, "", name)
        if (name ~ /^\.\//) sub(/^.*:/, "", name)
        gsub(/\\/, "\\\\", name); gsub(/"/, "\\\"", name)
        if (length(name) > 110) name = substr(name, 1, 110) "..."
        printf "%s{\"function\": \"%s\", \"instructions_per_cell_step\": %.1f}", (count ? ", " : ""), name, ir / cs
        count++
      }')
  point="{\"cells\": $n, \"steps\": $steps, \"instructions\": $ir, \"instructions_per_cell_step\": $per, \"top\": [$top]}"
  echo "$point"
  points+=("$point")
  if [[ -n "$max" ]] && awk -v p="$per" -v m="$max" 'BEGIN { exit !(p > m) }'; then
    echo "callgrind-cell-step: N = $n: $per instructions per cell-step exceeds the bound $max" >&2
    status=1
  fi
done

joined=$(IFS=,; echo "${points[*]}")
mkdir -p "$(dirname "$out")"
printf '{"tool": "callgrind", "scene": "%s", "git_sha": "%s", "git_dirty": %s, "valgrind": "%s",\n "definition": "total Ir of the whole ep1d run process / (cells x steps)",\n "anchor_instructions_per_cell_step": 5000,\n "points": [%s]}\n' \
  "${scene#"$root"/}" "$sha" "$dirty" "$(valgrind --version)" "$joined" >"$out.tmp.$$"
mv -f "$out.tmp.$$" "$out"
echo "callgrind-cell-step: wrote $out" >&2
exit $status
