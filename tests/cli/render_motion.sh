#!/usr/bin/env bash
# articula render TEXT: video and PNG frames exist, decode and have the expected frame count;
# contact sheets; usage errors.
set -u
articula=$1
src=$2
lib="$src/tests/data/speech/privet.json"   # a small fixture library with м and а
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
export -n DISPLAY

# "мама": 0.2 s rest + 4 sounds x 0.2 s + 0.2 s rest = 1.2 s -> frames k/30 for k = 0..36.
"$articula" render "мама" --library "$lib" -o "$tmp/m.mp4" --size 96x96 2>"$tmp/err" \
  || { cat "$tmp/err"; fail "video render failed"; }
n=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames,codec_name,width,height -of csv=p=0 "$tmp/m.mp4")
[ "$n" = "h264,96,96,37" ] || fail "ffprobe says '$n', expected h264,96,96,37"
ls -a "$tmp" | grep -q partial && fail "a temporary video was left behind"

"$articula" render "ма" --library "$lib" -o "$tmp/frames/%04d.png" --size 64x48 --fps 10 2>/dev/null \
  || fail "frame render failed"
# 0.2 + 2 x 0.2 + 0.2 = 0.8 s at 10 fps -> 9 frames, 0000..0008
[ "$(ls "$tmp/frames" | wc -l)" = 9 ] || fail "expected 9 PNG frames, got $(ls "$tmp/frames" | wc -l)"
[ -f "$tmp/frames/0000.png" ] && [ -f "$tmp/frames/0008.png" ] || fail "frames are numbered from 0"
ffprobe -v error "$tmp/frames/0004.png" || fail "frame 4 does not decode"

# The built-in head's video is smoothed by FXAA by default (as a character's), not multisampled.
for aa in default fxaa msaa; do
  "$articula" render "ма" --library "$lib" -o "$tmp/aa-$aa/%02d.png" --size 96x96 --fps 10 \
    --antialias $aa 2>/dev/null || fail "--antialias $aa failed"
done
cmp -s "$tmp/aa-default/04.png" "$tmp/aa-fxaa/04.png" || fail "the default is not FXAA"
cmp -s "$tmp/aa-fxaa/04.png" "$tmp/aa-msaa/04.png" && fail "--antialias msaa changed nothing"

"$articula" render "ма" --library "$lib" -o "$tmp/still.png" 2>"$tmp/err"; [ $? = 2 ] || fail "phrase to .png must exit 2"
grep -q "frame pattern" "$tmp/err" || fail "the error explains the outputs"
"$articula" render "ма" --library "$lib" -o "$tmp/x.mp4" --size 63x64 2>"$tmp/err"; [ $? -ne 0 ] || fail "odd video size must fail"
grep -q "even" "$tmp/err" || fail "the odd-size error says why"
printf 'ма\xff' > "$tmp/bad.txt"
"$articula" render -f "$tmp/bad.txt" --library "$lib" -o "$tmp/y.mp4" 2>"$tmp/err"; [ $? = 1 ] || fail "invalid UTF-8 must exit 1"
grep -q "byte 4" "$tmp/err" || fail "invalid UTF-8 names the byte: $(cat "$tmp/err")"
[ -e "$tmp/y.mp4" ] && fail "no video for bad input"

"$articula" render --contact-sheet --library "$lib" -o "$tmp/sheet.png" --size 64x64 --columns 4 2>/dev/null \
  || fail "contact sheet failed"
wh=$(od -An -tu1 -j16 -N8 "$tmp/sheet.png" | awk '{print $3*256+$4, $7*256+$8}')
# 11 poses in 4 columns -> 3 rows of (64 + caption 46 + pad 8) under a 44 px title.
[ "$wh" = "$((8 + 4 * 72)) $((44 + 8 + 3 * 118))" ] || fail "contact sheet is $wh"
echo "render motion CLI: ok"
