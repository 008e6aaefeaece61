#!/usr/bin/env bash
# The README's second command: install, build, and run every test.
# STRALE_FUZZ_SECONDS (default 60; 0 skips) sets the length of the scene-language fuzz run.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
# A short libFuzzer run over the scene language (its own clang build): any crash fails the tests.
fuzz_seconds=${STRALE_FUZZ_SECONDS:-60}
if [ "$fuzz_seconds" -gt 0 ]; then
  scripts/fuzz-sdl.sh "$fuzz_seconds" > build/fuzz.log 2>&1 || { tail -40 build/fuzz.log; exit 1; }
  tail -1 build/fuzz.log
fi
ctest --test-dir build --output-on-failure -j "$(nproc)"
