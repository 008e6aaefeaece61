#!/usr/bin/env bash
# Regenerates docs/figures/curves/ with strale-curve (the lecture notes' curve figures and a
# few single-curve plots). Usage: scripts/curve-figures.sh [path/to/strale-curve]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
tool="${1:-}"
if [ -z "$tool" ]; then
  build="$root/build-curves"
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release > /dev/null
  cmake --build "$build" --target strale-curve > /dev/null
  tool="$build/src/app/strale-curve/strale-curve"
fi
out="$root/docs/figures/curves"
mkdir -p "$out"

for name in nurbs-weights circle de-casteljau midpoint chaikin fourpoint trim; do
  "$tool" figure "$name" -o "$out/$name.svg"
  "$tool" figure "$name" -o "$out/$name.png"
done

# The notes' exact circle through the command line, as the issue writes it.
w=0.7071067811865476
"$tool" nurbs --degree 2 --knots 0,0,0,1,1,2,2,3,3,4,4,4 \
  --points "1,0;1,1;0,1;-1,1;-1,0;-1,-1;0,-1;1,-1;1,0" \
  --weights "1,$w,1,$w,1,$w,1,$w,1" -o "$out/nurbs-circle-cli.svg"
"$tool" bspline --degree 3 --knots 0,0,0,0,1,2,3,4,5,6,6,6,6 \
  --points "0,0;1,2;2,3;3,1;4,0;5,3;6,4;7,2;8,0" -o "$out/bspline-cli.png"
"$tool" bezier --points "0,0;1,3;4,3.2;5,0.2" -o "$out/bezier-cli.svg"
"$tool" midpoint --points "0,0;4,1;6,5;3,8;-1,6;-3,3;-2,1" --closed --iterations 5 --m 6 \
  -o "$out/midpoint-m6-cli.png"
echo "figures written to $out"
