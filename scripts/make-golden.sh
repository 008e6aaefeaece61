#!/usr/bin/env bash
# Regenerates the golden images in tests/golden/ref/ with Debian's POV-Ray 3.7, from the list in
# tests/golden/manifest.txt. Run it after adding a scene; commit the PNGs it writes.
# Usage: scripts/make-golden.sh [name ...]   (no names: every scene of the manifest)
set -euo pipefail
cd "$(dirname "$0")/.."
command -v povray >/dev/null || { echo "povray is not installed (apt-get install povray povray-includes)" >&2; exit 1; }
mkdir -p tests/golden/ref
grep -v '^#' tests/golden/manifest.txt | while read -r name scene w h switches _psnr _ssim; do
  [ -n "$name" ] || continue
  if [ $# -gt 0 ] && ! printf '%s\n' "$@" | grep -qx "$name"; then continue; fi
  echo "golden: $name"
  povray "+I$scene" "+Otests/golden/ref/$name.png" "+W$w" "+H$h" ${switches//,/ } -D -V +WT2 \
    +L/usr/share/povray-3.7/include >/dev/null 2>"tests/golden/ref/$name.log" || {
      echo "povray failed on $scene:" >&2; cat "tests/golden/ref/$name.log" >&2; exit 1; }
  rm -f "tests/golden/ref/$name.log"
done
