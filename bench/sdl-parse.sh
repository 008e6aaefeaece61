#!/usr/bin/env bash
# Parse-time benchmark: each scene of bench/scenes/parse_*.pov parsed by POV-Ray 3.7
# (`povray -F -D +W16 +H16`, its reported Parse Time, plus wall time) and by `strale --parse-only`,
# alternating in the same run. Prints per scene the best of N runs and the ratio strale / POV-Ray
# (goal: <= 0.5 of POV-Ray's parse time).
# Usage: bench/sdl-parse.sh [runs=3] [strale executable]
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
runs=${1:-3}
strale=$(realpath "${2:-${STRALE:-$root/build/src/app/strale/strale}}")
povray=${POVRAY:-povray}
[[ -x $strale ]] || { echo "no strale at $strale (give its path as the second argument)"; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

now() { date +%s.%N; }
min() { awk -v a="$1" -v b="$2" 'BEGIN { print (a == "" || b + 0 < a + 0) ? b : a }'; }
# Both print "Parse Time: ... (4.287 seconds)"; the last decimal number on that line is it.
seconds_in() { grep -m1 'Parse Time' "$1" | grep -oE '[0-9]+\.[0-9]+' | tail -1; }

printf '%-24s %10s %10s %10s %10s %8s %8s\n' scene pov_parse pov_wall strale_par strale_wall \
  ratio wall_rat
cd "$root/bench/scenes"
for scene in parse_*.pov; do
  pp="" pw="" sp="" sw=""
  for ((r = 0; r < runs; ++r)); do
    t0=$(now)
    "$povray" +I"$scene" -F -D +W16 +H16 >"$tmp/pov.log" 2>&1 || { echo "povray failed on $scene"; tail -3 "$tmp/pov.log"; }
    t1=$(now)
    "$strale" --parse-only +I"$scene" >"$tmp/strale.log" 2>&1 || { echo "strale failed on $scene"; tail -3 "$tmp/strale.log"; }
    t2=$(now)
    pp=$(min "$pp" "$(seconds_in "$tmp/pov.log")")
    sp=$(min "$sp" "$(seconds_in "$tmp/strale.log")")
    pw=$(min "$pw" "$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')")
    sw=$(min "$sw" "$(awk -v a="$t1" -v b="$t2" 'BEGIN { print b - a }')")
  done
  awk -v s="$scene" -v pp="$pp" -v pw="$pw" -v sp="$sp" -v sw="$sw" 'BEGIN {
    printf "%-24s %10.3f %10.3f %10.3f %10.3f %8.3f %8.3f\n", s, pp, pw, sp, sw,
           (pp > 0 ? sp / pp : 0), (pw > 0 ? sw / pw : 0) }'
done
