#!/usr/bin/env bash
# demo_smoke: scripts/demo --only planar2_line in lockstep finishes, every file the index links
# to exists (figures non-empty and of plausible size, video probed by ffprobe), every row of
# the report table passes, and index.html reads as a result in headless Chromium at 1280 px
# (page_check.py: the summary first, no raw Markdown, nothing wider than the page).
source "$(dirname "$0")/../processes/lib.sh"
export AUGTASK_DEMO_OUT=$work/demo AUGTASK_DEMO_PORT=$1
"$SRC/scripts/demo" --only planar2_line --skip-build > "$work/demo.log" 2>&1 || { tail -20 "$work/demo.log"; fail "scripts/demo failed"; }
index=$work/demo/index.md
[ -s "$index" ] && [ -s "$work/demo/index.html" ] || fail "no index"
grep -q "| FAIL |" "$index" && fail "a claim failed: $(grep '| FAIL |' "$index")"
rows=$(grep -c "| pass |" "$index")
[ "$rows" -ge 6 ] || fail "only $rows claim rows"
links=$(grep -oE '\]\([^)]+\)' "$index" | sed 's/^](//; s/)$//')
n=0
for l in $links; do
  f=$work/demo/$l
  [ -s "$f" ] || fail "index links to missing or empty $l"
  case "$l" in
    *figures/*.png) [ "$(stat -c %s "$f")" -gt 10000 ] || fail "figure $l is implausibly small" ;;
    *.mp4)
      info=$(ffprobe -v error -count_frames -select_streams v:0 \
        -show_entries stream=nb_read_frames,width,height -of csv=p=0 "$f")
      echo "video $l: $info (frames, width, height... as ffprobe prints them)"
      [ -n "$info" ] || fail "ffprobe cannot read $l" ;;
  esac
  n=$((n + 1))
done
# The singular-moment picture is the renderer's still of the first tick with sigma-hat < eps, and
# the demo ends with each stage's wall time.
grep -q "](planar2_line/singular_moment.png)" "$index" || fail "the index shows no singular-moment still"
grep -q "^render .*[0-9]" "$work/demo.log" || fail "no render stage time in the demo's output"
grep -q "^after the build: .* s wall, of which render" "$work/demo.log" || fail "no stage summary"
$PY "$SRC/tests/demo/page_check.py" "$work/demo/index.html" planar2_line ||
  fail "index.html does not read as a result in a browser (above)"
echo "demo_smoke: $rows claims pass; $n linked files present"
