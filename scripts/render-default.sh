#!/usr/bin/env bash
# The README's first command: install, build, and render the notes' Ex3.pov to examples/Ex3.png.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
build/src/app/strale/strale +Iexamples/Ex3.pov +W512 +H512 "$@"
