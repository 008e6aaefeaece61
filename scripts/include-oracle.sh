#!/bin/bash
# Compares Strale's standard include files with POV-Ray 3.7's, using the real POV-Ray as oracle.
#   scripts/include-oracle.sh [NAME.inc ...]      (default: every file in share/strale/include)
# For each file a probe scene (tests/includes/make-probe.py + tests/includes/calls/NAME.pov) is
# rendered twice by /usr/bin/povray: once in a folder holding only Strale's include files, once
# in a folder holding only POV-Ray's. POVINI points at an empty ini so that POV-Ray's default
# library path is not searched: a file missing on our side is an error, not a silent fallback.
# The #debug streams must match line for line and the probe images pixel for pixel
# (both sides run the same POV-Ray, so equal identifiers give equal pixels; a small change such as
# roughness 0.15 -> 0.16 in one tile is only 57 dB, so no PSNR tolerance is allowed).
# Exits 1 on any difference.
set -uo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
ours="${STRALE_INCLUDE:-$here/share/strale/include}"
theirs="${POVRAY_INCLUDE:-/usr/share/povray-3.7/include}"
povray="${POVRAY:-/usr/bin/povray}"
tmp="$(mktemp -d /tmp/include-oracle.XXXXXX)"
trap 'rm -rf "$tmp"' EXIT
: >"$tmp/empty.ini"
export POVINI="$tmp/empty.ini"

if [ $# -gt 0 ]; then names=("$@"); else
  names=()
  for f in "$ours"/*.inc; do names+=("$(basename "$f")"); done
fi

failed=0
run_side() { # side folder-of-includes probe-name -> side/NAME.debug, side/NAME.ppm
  local side="$1" incs="$2" name="$3" w="$4" h="$5"
  local dir="$tmp/$side"
  mkdir -p "$dir"
  rm -f "$dir"/*.inc "$dir"/*.map "$dir"/*.ttf "$dir"/probe_out*
  cp "$incs"/*.inc "$dir"/
  cp "$theirs"/*.map "$theirs"/*.ttf "$theirs"/*.png "$dir"/ 2>/dev/null || true
  cp "$tmp/probe.pov" "$dir/probe.pov"
  (cd "$dir" && timeout 300 "$povray" +Iprobe.pov +Oprobe.ppm +FP -D -A +W"$w" +H"$h" \
      +GDprobe.debug -GS -GR +L"$dir" +WT1 >"$dir/log.txt" 2>&1)
}

for name in "${names[@]}"; do
  base="${name%.inc}"
  if [ ! -f "$theirs/$name" ]; then echo "SKIP $name: POV-Ray has no such file"; continue; fi
  PROBE_OURS_DIR="$ours" PROBE_SIZE_FILE="$tmp/size" python3 "$here/tests/includes/make-probe.py" "$theirs" "$name" \
      "$here/tests/includes/calls" >"$tmp/probe.pov" 2>"$tmp/coverage" || {
    echo "FAIL $name: probe generation failed"; failed=1; continue; }
  read -r cols rows skies <"$tmp/size"
  w=$((cols * 32)); h=$((rows * 32))
  ok=1
  if grep -q "^MISSING" "$tmp/coverage"; then
    echo "FAIL $name: $(grep "^MISSING" "$tmp/coverage")"; ok=0
  fi
  for side in ours theirs; do
    incs="$ours"; [ "$side" = theirs ] && incs="$theirs"
    if ! run_side "$side" "$incs" "$name" "$w" "$h"; then
      echo "FAIL $name: povray failed with $side include files:"
      grep -iE -B2 -A4 "error" "$tmp/$side/log.txt" | head -20
      ok=0
    fi
  done
  if [ $ok = 1 ]; then
    if ! diff "$tmp/theirs/probe.debug" "$tmp/ours/probe.debug" >"$tmp/diff"; then
      echo "FAIL $name: #debug output differs (< POV-Ray, > Strale):"
      head -20 "$tmp/diff"
      ok=0
    fi
    for out in "$tmp/theirs"/probe_out*; do # files the probe writes (df3, meshes)
      [ -e "$out" ] || continue
      if ! cmp -s "$out" "$tmp/ours/$(basename "$out")"; then
        echo "FAIL $name: written file $(basename "$out") differs"; ok=0
      fi
    done
    # each sky_sphere alone, seen by the same camera (clock selects it)
    for ((k = 1; k <= skies; k++)); do
      for side in ours theirs; do
        (cd "$tmp/$side" && timeout 300 "$povray" +Iprobe.pov +Osky$k.ppm +FP -D -A +W96 +H72 \
            +K$k -GA +L"$tmp/$side" >/dev/null 2>&1) || { echo "FAIL $name: sky render $k failed ($side)"; ok=0; }
      done
      sky="$(python3 "$here/tests/includes/psnr.py" "$tmp/theirs/sky$k.ppm" "$tmp/ours/sky$k.ppm")"
      case "$sky" in
        identical*) ;;
        *) echo "FAIL $name: sky_sphere $k differs: $sky"; ok=0 ;;
      esac
    done
    if ! cmp -s "$tmp/theirs/probe.ppm" "$tmp/ours/probe.ppm"; then
      psnr="$(python3 "$here/tests/includes/psnr.py" "$tmp/theirs/probe.ppm" "$tmp/ours/probe.ppm" $cols)"
      case "$psnr" in
        identical*) ;;
        *) echo "FAIL $name: image differs: $psnr"; ok=0 ;;
      esac
    fi
  fi
  lines=$(wc -l <"$tmp/theirs/probe.debug" 2>/dev/null || echo 0)
  if [ $ok = 1 ]; then echo "ok   $name ($lines debug lines, ${cols}x$rows tiles)"; else failed=1; fi
  grep -v "^MISSING" "$tmp/coverage" | sed 's/^/     /' 
done
exit $failed
