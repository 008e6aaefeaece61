#!/usr/bin/env bash
# Renders the notes' Ex3.pov at 2048x2048 with +A0.3 by POV-Ray 3.7 and by Strale, 2 threads
# each, alternating runs, and prints each wall time and the ratio Strale / POV-Ray (goal <= 0.5).
# Usage: bench/render-ex3.sh [runs] [size]
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-3}
size=${2:-2048}
strale=build/src/app/strale/strale
[ -x "$strale" ] || { echo "build strale first (scripts/build.sh)" >&2; exit 1; }
command -v povray >/dev/null || { echo "povray is not installed" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
args=(+Iexamples/Ex3.pov +W"$size" +H"$size" +A0.3 +WT2 -D)
now() { date +%s.%N; }
calc() { awk "BEGIN { printf \"%.6f\", $1 }"; }
pov_total=0; strale_total=0
for i in $(seq "$runs"); do
  t0=$(now); povray "${args[@]}" +O"$tmp/pov.png" +L/usr/share/povray-3.7/include >/dev/null 2>&1; t1=$(now)
  "$strale" "${args[@]}" +O"$tmp/strale.png" >/dev/null 2>&1; t2=$(now)
  p=$(calc "$t1 - $t0"); s=$(calc "$t2 - $t1")
  printf 'run %d: povray %.3f s, strale %.3f s\n' "$i" "$p" "$s"
  pov_total=$(calc "$pov_total + $p"); strale_total=$(calc "$strale_total + $s")
done
printf 'Ex3 %dx%d +A0.3, 2 threads, %d runs: povray %.3f s, strale %.3f s, ratio strale/povray = %.3f\n' \
  "$size" "$size" "$runs" "$(calc "$pov_total / $runs")" "$(calc "$strale_total / $runs")" \
  "$(calc "$strale_total / $pov_total")"
