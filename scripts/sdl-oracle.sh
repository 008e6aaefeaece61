#!/bin/bash
# Regenerates the scene-language oracle files with Debian's POV-Ray 3.7:
#   tests/sdl/oracle/NAME.pov  ->  NAME.debug  (the #debug stream, via +GD)
# The sdl tests parse each NAME.pov with Strale and compare its #debug text with NAME.debug.
# Needs povray only when run; the generated files are committed.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
dir="$here/tests/sdl/oracle"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
for pov in "$dir"/*.pov; do
  name="$(basename "$pov" .pov)"
  rm -f "$dir/$name.debug.tmp"
  # POV-Ray writes streams only beside the image, so the file is made in the oracle folder.
  (cd "$dir" && povray +I"$name.pov" +GD"$name.debug.tmp" -F -D +W16 +H16 \
      +L/usr/share/povray-3.7/include >"$tmp/log.txt" 2>&1) || {
    echo "povray failed on $name.pov:" >&2
    grep -i "error" "$tmp/log.txt" >&2 || true
    exit 1
  }
  mv "$dir/$name.debug.tmp" "$dir/$name.debug"
  echo "wrote $name.debug ($(wc -l <"$dir/$name.debug") lines)"
done
