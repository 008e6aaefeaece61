#!/usr/bin/env bash
# SDL probes: tests/sdl_probes/*.pov print with #debug; their output must equal POV-Ray 3.7's.
#   scripts/sdl-probes.sh --refresh   run the real povray, store tests/sdl_probes/expected/*.txt
#   scripts/sdl-probes.sh [strale]    run strale (default build-proof/.../strale) and diff
# The summary counts probe lines that match, differ, or belong to probes in pending.txt.
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir=$root/tests/sdl_probes
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# POV-Ray writes stream files only beside its output image, so probes run in a scratch copy.
mkdir -p "$tmp/run" && cp "$dir"/*.pov "$dir"/*.inc "$tmp/run/"

if [[ ${1:-} == --refresh ]]; then
  povray=${POVRAY:-povray}
  for f in "$dir"/*.pov; do
    name=$(basename "$f" .pov)
    if ! (cd "$tmp/run" && "$povray" +I"$name.pov" -F -D +W16 +H16 +GD"$name.txt" \
          >"$tmp/$name.log" 2>&1); then
      echo "povray failed on $name.pov:"; tail -5 "$tmp/$name.log"; exit 1
    fi
    cp "$tmp/run/$name.txt" "$dir/expected/$name.txt"
    echo "$name: $(wc -l <"$dir/expected/$name.txt") lines"
  done
  exit 0
fi

strale=$(realpath "${1:-$root/build/src/app/strale/strale}")
match=0 differ=0 pending_lines=0 failed=0
for f in "$dir"/*.pov; do
  name=$(basename "$f" .pov)
  expected=$dir/expected/$name.txt
  [[ -f $expected ]] || { echo "$name: no expected output (run --refresh)"; failed=1; continue; }
  (cd "$tmp/run" && "$strale" --parse-only +W16 +H16 +I"$name.pov" +GD"$tmp/$name.txt" >"$tmp/$name.log" 2>&1)
  [[ -f $tmp/$name.txt ]] || : >"$tmp/$name.txt"
  # Line-by-line agreement, counted over the expected lines.
  same=$(awk 'NR == FNR { want[FNR] = $0; next } (FNR in want) && want[FNR] == $0' \
    "$expected" "$tmp/$name.txt" | wc -l)
  total=$(wc -l <"$expected")
  reason=$(sed -n "s/^$name\.pov *| *//p" "$dir/pending.txt" 2>/dev/null)
  if [[ -n $reason ]]; then
    pending_lines=$((pending_lines + total))
    echo "$name: pending ($reason): $same of $total lines match"
  elif cmp -s "$expected" "$tmp/$name.txt"; then
    match=$((match + total)); echo "$name: ok ($total lines)"
  else
    match=$((match + same)); differ=$((differ + total - same)); failed=1
    echo "$name: DIFFERS ($same of $total lines match)"
    diff "$expected" "$tmp/$name.txt" | head -${STRALE_PROBE_DIFF_LINES:-10}
    grep -m3 'error' "$tmp/$name.log"
  fi
done
echo "probe lines: $match match, $differ differ, $pending_lines in pending probes"
exit $failed
