#!/usr/bin/env bash
# articula render TEXT --character: the user's own mesh (the VALID avatar of tests/data/heads)
# speaks. The frames are looked at: the face fills the picture with its own texture, the mouth
# moves between the rest frame and the open vowel while the forehead stays still, the voice is
# muxed when eSpeak speaks, and bad usage and bad files get their exit codes.
source "$(dirname "$0")/common.bash" "$@"
need python3 ffmpeg ffprobe
avatar="$src/tests/data/heads/valid-avatar/White_M_1_Casual.glb"

character_of valid "$avatar" "$tmp/valid.json" || { fail "character fit of the VALID avatar failed"; finish; }

# "ма" with the Russian library: 0.2 s rest + 2 sounds x 0.2 s + 0.2 s rest = 0.8 s, at 10 fps
# frames 0..8; frame 0 is the rest, а (0.4..0.6 s) is widest as its pose is reached, frame 6.
"$articula" render "ма" --character "$tmp/valid.json" --size 160x120 --fps 10 --no-caption \
  -o "$tmp/f/%02d.png" 2>"$tmp/err" || { cat "$tmp/err"; fail "render --character failed"; }
expect_eq "$(ls "$tmp/f" 2>/dev/null | wc -l)" 9 "PNG frames of 'ма' at 10 fps"
for k in 00 06; do
  ffmpeg -v error -i "$tmp/f/$k.png" -f rawvideo -pix_fmt rgb24 "$tmp/$k.rgb" || fail "frame $k decodes"
done
python3 - "$tmp/00.rgb" "$tmp/06.rgb" >"$tmp/look.out" <<'EOF' || { cat "$tmp/look.out"; fail "the frames do not look right"; }
import sys
w, h = 160, 120
rest, open_ = (open(p, "rb").read() for p in sys.argv[1:3])
bg = rest[0:3]
def px(img, x, y): return img[(y * w + x) * 3:(y * w + x) * 3 + 3]
# The face fills the middle: most of the centre column is not background.
face = [px(rest, x, y) for y in range(30, 90) for x in range(60, 100)]
filled = sum(p != bg for p in face) / len(face)
assert filled > 0.95, f"only {filled:.0%} of the face box is drawn"
# Its own texture: skin is red over green over blue, and varies (not one flat colour).
r = sum(p[0] for p in face) / len(face); g = sum(p[1] for p in face) / len(face); b = sum(p[2] for p in face) / len(face)
assert r > g > b, f"face mean colour {r:.0f} {g:.0f} {b:.0f} is not skin"
assert len(set(face)) > 200, f"only {len(set(face))} colours: the texture is not drawn"
# What changed between rest and а: below the eyes only, in the middle.
diff = [(x, y) for y in range(h) for x in range(w)
        if max(abs(a - c) for a, c in zip(px(rest, x, y), px(open_, x, y))) > 24]
assert len(diff) > 40, f"only {len(diff)} pixels change from rest to а: the mouth does not move"
cx = sum(x for x, _ in diff) / len(diff); cy = sum(y for _, y in diff) / len(diff)
assert 65 < cx < 95 and cy > 62, f"the change is centred at ({cx:.0f}, {cy:.0f}), not at the mouth"
top = [d for d in diff if d[1] < 40]
assert not top, f"{len(top)} pixels of the forehead and eyes moved"
print(f"face box {filled:.0%} drawn, {len(set(face))} colours; {len(diff)} pixels move, centred ({cx:.0f}, {cy:.0f})")
EOF
cat "$tmp/look.out"

# eSpeak's voice is muxed into the video, as for the built-in head.
if "$articula" render "мама" --character "$tmp/valid.json" --phonemizer espeak --size 96x96 \
     -o "$tmp/voiced.mp4" 2>"$tmp/err"; then
  streams=$(ffprobe -v error -show_entries stream=codec_type -of csv=p=0 "$tmp/voiced.mp4" | sort | tr '\n' ' ')
  expect_eq "$streams" "audio video " "the voiced character video's streams"
else
  cat "$tmp/err"; fail "render --character --phonemizer espeak failed"
fi

# Stills: at rest and in an Oculus viseme by name; the open jaw changes the lower face only.
"$articula" render --character "$tmp/valid.json" --size 96x72 -o "$tmp/rest.png" 2>"$tmp/err" \
  || { cat "$tmp/err"; fail "a still of the character at rest"; }
"$articula" render --character "$tmp/valid.json" --pose viseme_aa --framing mouth --size 96x72 \
  -o "$tmp/aa-mouth.png" 2>"$tmp/err" || { cat "$tmp/err"; fail "a still in viseme_aa"; }
"$articula" render --character "$tmp/valid.json" --pose aa --size 96x72 -o "$tmp/aa.png" 2>/dev/null \
  || fail "a still in aa (the viseme's short name)"
cmp -s "$tmp/rest.png" "$tmp/aa.png" && fail "the aa still looks like the rest"
"$articula" render --character "$tmp/valid.json" --pose nosuch -o "$tmp/n.png" 2>"$tmp/err"
expect_eq $? 1 "an unknown pose"
grep -q "'nosuch' is neither a pose" "$tmp/err" || fail "the error names the pose: $(cat "$tmp/err")"

# Usage and bad input.
"$articula" render "ма" --character "$tmp/valid.json" --library "$src/poses/ru.json" \
  -o "$tmp/x.mp4" 2>"$tmp/err"
expect_eq $? 2 "--character with --library"
grep -q "drop --library" "$tmp/err" || fail "the usage error says what to do: $(cat "$tmp/err")"
"$articula" render --character "$tmp/valid.json" --contact-sheet -o "$tmp/x.png" 2>"$tmp/err"
expect_eq $? 2 "--character with --contact-sheet"
"$articula" render "ма" --character "$tmp/missing.json" -o "$tmp/x.mp4" 2>"$tmp/err"
expect_eq $? 1 "a missing character file"
grep -q "missing.json" "$tmp/err" || fail "the error names the file: $(cat "$tmp/err")"
[ -e "$tmp/x.mp4" ] && fail "no video for bad input"
finish
