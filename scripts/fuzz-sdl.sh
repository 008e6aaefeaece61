#!/usr/bin/env bash
# Builds the libFuzzer target over the scene-language front end (clang, ASan, UBSan) and runs it.
# Usage: scripts/fuzz-sdl.sh [seconds=60] [extra libFuzzer flags...]
# Exit code non-zero when the fuzzer finds a crash, a hang or a non-ParseError exception;
# the offending input is then in build-fuzz/artifacts/.
set -euo pipefail
seconds=${1:-60}
shift || true
root=$(cd "$(dirname "$0")/.." && pwd)
build=${STRALE_FUZZ_BUILD:-$root/build-fuzz}
cxx=${CXX_FUZZ:-$(command -v clang++-14 || command -v clang++)}

if [[ ! -f $build/build.ninja ]]; then
  cmake -S "$root/tests/fuzz" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER="$cxx" \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
fi
cmake --build "$build" --target sdl_fuzz -j"${STRALE_FUZZ_JOBS:-2}"

# Work in a scratch folder: the corpus grows there, never in the committed seed corpus, and any
# file a scene might name stays out of the tree.
work=$build/run
mkdir -p "$work/corpus" "$build/artifacts"
cd "$work"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
"$build/sdl_fuzz" "$work/corpus" "$root/tests/fuzz/corpus" \
  -dict="$root/tests/fuzz/pov.dict" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
  -max_len=4096 -artifact_prefix="$build/artifacts/" -print_final_stats=1 "$@"
