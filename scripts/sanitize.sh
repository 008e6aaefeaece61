#!/usr/bin/env bash
# The test suite under AddressSanitizer and UndefinedBehaviorSanitizer (g++, -O1), in
# build-sanitize/. Any sanitizer report fails the test that met it (halt_on_error).
# STRALE_SANITIZE_SET picks how much: "ci" (default: the libraries below the renderer and the
# executables' option parsing and file readers, about ten minutes on two cores from a cold
# cache) or "all" (every target and test).
# Usage: scripts/sanitize.sh
set -euo pipefail
cd "$(dirname "$0")/.."
set_name=${STRALE_SANITIZE_SET:-ci}
build=${STRALE_SANITIZE_BUILD:-build-sanitize}
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
jobs=${STRALE_SANITIZE_JOBS:-$(nproc)}
if [[ $set_name == all ]]; then
  cmake --build "$build" -j"$jobs"
  ctest --test-dir "$build" --output-on-failure -j"$jobs"
else
  # Small libraries with their own tests: math, images, meshes and their files, the command
  # line, user functions; they build in minutes, unlike the scene language and the renderer.
  targets=(math/math_test image/image_test mesh/mesh_test app/app_test functions/functions_test)
  cmake --build "$build" -j"$jobs" --target "${targets[@]##*/}"
  for t in "${targets[@]}"; do
    echo "sanitize: $t"
    "$build/tests/$t" --gtest_brief=1
  done
fi
