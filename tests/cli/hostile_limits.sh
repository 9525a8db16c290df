#!/usr/bin/env bash
# Hostile input to the CLI (issue 13): NaN and infinities in numeric options are usage
# errors (exit 2); sizes over the documented limits are refused before anything is
# allocated (run under a virtual-memory cap the old code exceeded); fonts that are not fonts
# fall back to DejaVu Sans with a warning; captions on tiny frames; no temporary video left.
# Usage: bash hostile_limits.sh <path-to-articula> <source-dir>
source "$(dirname "$0")/common.bash" "$@"
lib="$src/tests/data/speech/privet.json"   # a small fixture library with м and а
# A cap on virtual memory proves the refusal allocates nothing big. ASan reserves terabytes
# of address space, so its build runs these without the cap.
cap=1000000  # KiB: 1 GB
grep -q __asan_init "$articula" && cap=unlimited
capped() { (ulimit -v "$cap"; "$@"); }

# 1. Non-finite numbers are usage errors in every command's numeric options.
for value in nan NaN -nan inf -inf 1e999; do
    for opt in --fps --rate --padding --pause-word --pause-comma --pause-sentence; do
        "$articula" say "ма" --library "$lib" "$opt" "$value" -o "$tmp/t.json" 2>"$tmp/err"
        rc=$?
        [ $rc = 2 ] || fail "say $opt $value: exit $rc, expected 2 ($(head -c 200 "$tmp/err"))"
    done
    for opt in --fps --rate --padding --pause-word; do
        "$articula" render "ма" --library "$lib" "$opt" "$value" -o "$tmp/v.mp4" 2>"$tmp/err"
        rc=$?
        [ $rc = 2 ] || fail "render $opt $value: exit $rc, expected 2"
    done
    for opt in --su --sv; do
        "$articula" mesh "$opt" "$value" -o "$tmp/m.obj" 2>/dev/null
        rc=$?
        [ $rc = 2 ] || fail "mesh $opt $value: exit $rc, expected 2"
    done
    "$articula" render --contact-sheet --columns "$value" --library "$lib" -o "$tmp/s.png" 2>/dev/null
    rc=$?
    [ $rc = 2 ] || fail "render --columns $value: exit $rc, expected 2"
done
"$articula" say "ма" --library "$lib" --fps nan -o "$tmp/t.json" 2>"$tmp/err"
grep -q "not a finite number" "$tmp/err" || fail "the NaN error says why: $(cat "$tmp/err")"
[ -e "$tmp/t.json" ] && fail "no track for a usage error"

# 2. Sizes over the limits: refused at once, with a clear message, nothing allocated.
capped "$articula" mesh --su 4096 --sv 4096 -o "$tmp/m.obj" 2>"$tmp/err"
rc=$?
[ $rc = 2 ] || fail "mesh 4096x4096: exit $rc, expected 2 ($(cat "$tmp/err"))"
grep -q "at most 262144 samples" "$tmp/err" || fail "the mesh limit is named: $(cat "$tmp/err")"
capped "$articula" mesh --su 512 --sv 512 -o "$tmp/m.obj" 2>"$tmp/err" \
    || fail "mesh 512x512 (the largest allowed) must fit in the cap: $(cat "$tmp/err")"
[ "$(grep -c '^v ' "$tmp/m.obj")" = 262144 ] || fail "512x512 mesh has the wrong vertex count"
capped "$articula" render --contact-sheet --library "$lib" --size 8192x8192 -o "$tmp/s.png" 2>"$tmp/err"
rc=$?
[ $rc = 2 ] || fail "contact sheet of 8192x8192 cells: exit $rc, expected 2 ($(cat "$tmp/err"))"
grep -q "at most 8192 on a side" "$tmp/err" || fail "the sheet limit is named: $(cat "$tmp/err")"
[ -e "$tmp/s.png" ] && fail "no sheet for a refused size"
head -c $((2 * 1024 * 1024)) /dev/zero | tr '\0' 'a' > "$tmp/big.txt"
capped "$articula" say -f "$tmp/big.txt" --library "$lib" -o "$tmp/t.json" 2>"$tmp/err"
rc=$?
[ $rc = 1 ] || fail "2 MiB of text: exit $rc, expected 1 ($(cat "$tmp/err"))"
grep -q "larger than 1 MiB" "$tmp/err" || fail "the text limit is named: $(cat "$tmp/err")"
# 1000 pauses of 10 s at rate 0.05: 200,000 s of speech, over the 48 h limit, refused
# before a frame is made (at 1000 fps that would be 200 million frames).
long=$(printf 'м %.0s' $(seq 1000))
capped "$articula" say "$long" --library "$lib" --rate 0.05 --pause-word 10 --fps 1000 \
    -o "$tmp/t.json" 2>"$tmp/err"
rc=$?
[ $rc = 1 ] || fail "a 200,000 s track: exit $rc, expected 1 ($(cat "$tmp/err"))"
grep -q "longer than the limit of 172800 s" "$tmp/err" || fail "the length limit is named: $(cat "$tmp/err")"
[ -e "$tmp/t.json" ] && fail "no track for a refused length"

# 3. Fonts that are not fonts: a warning naming the file, then the default font.
head -c 3000 /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf > "$tmp/cut.ttf"
for font in /etc/passwd "$tmp/cut.ttf" /dev/zero; do
    capped env ARTICULA_FONT="$font" "$articula" render --contact-sheet --library "$lib" \
        --size 64x64 -o "$tmp/s.png" 2>"$tmp/err" || fail "ARTICULA_FONT=$font: exit $? ($(cat "$tmp/err"))"
    grep -q "warning: font $font" "$tmp/err" || fail "ARTICULA_FONT=$font: no warning: $(cat "$tmp/err")"
    [ -s "$tmp/s.png" ] || fail "ARTICULA_FONT=$font: no sheet"
    rm -f "$tmp/s.png"
done
# A font whose character map sends 'A'..'Z' to glyphs it does not have (fuzz_font's seed):
# stb_truetype read past the file's bytes with them (ASan in the sanitizer run of this
# script); FreeType draws the missing-glyph box instead.
capped env ARTICULA_FONT="$src/fuzz/corpus/fuzz_font/minimal.ttf" "$articula" render "ма AZ" \
    --library "$lib" --size 64x48 -o "$tmp/fm/%05d.png" 2>"$tmp/err" ||
    fail "a font with glyph indices past its glyphs: exit $? ($(cat "$tmp/err"))"
grep -q "warning: font" "$tmp/err" && fail "minimal.ttf is a usable font: $(cat "$tmp/err")"
ARTICULA_FONT=/etc/passwd "$articula" render "ма" --library "$lib" --size 64x64 -o "$tmp/f.mp4" \
    2>"$tmp/err" || fail "a caption with a bad font: $(cat "$tmp/err")"

# 4. Captions on frames shorter than the caption band (16..26 px once wrote above row 0).
for h in 16 20 26; do
    "$articula" render "ма" --library "$lib" --size "64x$h" -o "$tmp/fr$h/%05d.png" 2>"$tmp/err" \
        || fail "64x$h frames: $(cat "$tmp/err")"
    [ "$(ls "$tmp/fr$h" | wc -l)" = 25 ] || fail "64x$h: expected 25 frames"
done
"$articula" render "ма" --library "$lib" --size 16x16 -o "$tmp/fr16x16/%05d.png" 2>/dev/null \
    || fail "16x16 frames"
"$articula" render "ма" --library "$lib" --size 64x20 -o "$tmp/v.mp4" 2>"$tmp/err" \
    || fail "64x20 video: $(cat "$tmp/err")"
[ -s "$tmp/v.mp4" ] || fail "64x20 video is empty"
ls -a "$tmp" | grep -q partial && fail "a temporary video was left behind: $(ls -a "$tmp")"

finish
