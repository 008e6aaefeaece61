#!/usr/bin/env bash
# Cross-checks tests/sdl_errors/manifest.txt against POV-Ray 3.7 itself: every case must be a
# parse error for POV-Ray too, reported in the same file and on the same line (POV-Ray prints
# no column). Prints one line per case and a summary; exit 1 if any case disagrees.
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cases=$root/tests/sdl_errors/cases
povray=${POVRAY:-povray}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
agree=0 differ=0
while IFS='|' read -r name where phrase chain rest; do
  name=$(echo "$name" | sed 's/^ *//; s/ *$//'); where=$(echo "$where" | sed 's/^ *//; s/ *$//')
  [[ -z $name || $name == \#* ]] && continue
  want_file=${where%%:*}; rest_loc=${where#*:}; want_line=${rest_loc%%:*}
  (cd "$cases" && "$povray" +I"$name" -F -D +W16 +H16 >"$tmp/fatal.txt" 2>&1)
  rc=$?
  got=$(grep -m1 -o "File '[^']*' line [0-9]*" "$tmp/fatal.txt" 2>/dev/null || true)
  got_file=$(basename "$(echo "$got" | sed -n "s/File '\(.*\)' line.*/\1/p")" 2>/dev/null)
  got_line=$(echo "$got" | sed -n 's/.* line \([0-9]*\)/\1/p')
  msg=$(grep -m1 -E "Parse Error|Error" "$tmp/fatal.txt" 2>/dev/null | cut -c1-110)
  if [[ $rc -ne 0 && $got_file == "$want_file" && $got_line == "$want_line" ]]; then
    agree=$((agree + 1)); echo "ok      $name  $msg"
  else
    differ=$((differ + 1)); echo "DIFFER  $name  want $want_file:$want_line  povray rc=$rc $got_file:$got_line  $msg"
  fi
  rm -f "$tmp/fatal.txt"
done < "$root/tests/sdl_errors/manifest.txt"
echo "povray agrees on $agree cases, differs on $differ"
[[ $differ -eq 0 ]]
