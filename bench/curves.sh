#!/usr/bin/env bash
# Runs the curve benchmarks (Strale and Mesa's GLU in the same run, equal settings) and prints
# points per second and the tessellation speed ratios. Usage: bench/curves.sh [build dir]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build-curves}"
cmake --build "$build" --target curves_bench > /dev/null
json="$(mktemp)"
trap 'rm -f "$json"' EXIT
"$build/bench/curves/curves_bench" --benchmark_min_time=0.5 --benchmark_format=json > "$json"
python3 - "$json" <<'PY'
import json, sys
runs = {b["name"]: b for b in json.load(open(sys.argv[1]))["benchmarks"]}
def rate(name):
    return runs[name]["items_per_second"] / 1e6
print("evaluation (million points per second, one core):")
for n in ["BM_CurvePoint", "BM_CurveSamplerUniform/10000", "BM_CurveSamplerRandom",
          "BM_SurfacePoint", "BM_SurfacePointNormal"]:
    print(f"  {n:34s} {rate(n):8.1f}")
print("tessellation, Strale / GLU at equal settings (same vertex counts), CPU time:")
for s, g, what in [("BM_TessellateCurve_Strale/0", "BM_TessellateCurve_GLU/0", "curve, domain distance"),
                   ("BM_TessellateCurve_Strale/1", "BM_TessellateCurve_GLU/1", "curve, path length"),
                   ("BM_TessellateSurface_Strale/8", "BM_TessellateSurface_GLU/8", "surface, 8 steps/unit"),
                   ("BM_TessellateSurface_Strale/32", "BM_TessellateSurface_GLU/32", "surface, 32 steps/unit")]:
    ts, tg = runs[s]["cpu_time"], runs[g]["cpu_time"]
    vs, vg = runs[s]["vertices"], runs[g]["vertices"]
    print(f"  {what:24s} {vs:9.0f} vertices (GLU {vg:.0f})  {tg / ts:5.2f}x faster than GLU")
PY
