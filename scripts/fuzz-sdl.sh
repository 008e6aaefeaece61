#!/usr/bin/env bash
# The scene-language fuzz run (scripts/fuzz.sh sdl_fuzz). Usage: scripts/fuzz-sdl.sh [seconds=60]
exec "$(dirname "$0")/fuzz.sh" sdl_fuzz "$@"
