#!/usr/bin/env bash
# articula say: the track of "Привет, мир!" parses and has the structure docs/TRACKS.md
# describes; CSV, files, stdin, reports with line:column, invalid UTF-8 and libraries, usage.
# Usage: bash say.sh <path-to-articula> <source-dir>
source "$(dirname "$0")/common.bash" "$@"
need jq

# The shipped Russian library when it exists, else this test's own small library.
library_args=()
library_file=$src/poses/ru.json
if [ ! -f "$library_file" ]; then
    library_file=$src/tests/data/speech/privet.json
    library_args=(--library "$library_file")
fi
say() { "$articula" say "${library_args[@]}" "$@"; }
net_size=$(jq '.head.nu * .head.nv' "$library_file")

# 1. The JSON track of "Привет, мир!".
say "Привет, мир!" >"$tmp/track.json" 2>"$tmp/err" || fail "say exited $? ($(cat "$tmp/err"))"
jq empty "$tmp/track.json" || fail "the track is not JSON"
expect_eq "$(jq -r '.library | type' "$tmp/track.json")" string "library"
expect_eq "$(jq '.fps' "$tmp/track.json")" 30 "fps"
expect_eq "$(jq -r '[.sounds[] | select(.kind == "letter") | .key] | join(" ")' "$tmp/track.json")" \
    "п р и в е т м и р" "letter keys"
expect_eq "$(jq -r '[.sounds[] | .text] | join("|")' "$tmp/track.json")" \
    "|П|р|и|в|е|т|, |м|и|р|!|" "sound texts"
expect_eq "$(jq -r '[.sounds[] | .offset] | join(" ")' "$tmp/track.json")" \
    "0 0 2 4 6 8 10 12 14 16 18 20 21" "sound offsets (bytes)"
expect_eq "$(jq -r '[.sounds[] | select(.kind != "letter") | .key] | unique | join(" ")' \
    "$tmp/track.json")" "rest" "pauses and padding are rest"
expect_eq "$(jq -r '.sounds[0].kind + " " + .sounds[-1].kind' "$tmp/track.json")" "rest rest" \
    "padding at both ends"
expect_eq "$(jq '[.sounds[] | has("key","text","offset","start","end")] | all' "$tmp/track.json")" \
    true "sound fields"
expect_eq "$(jq '[range(1; .sounds | length) as $k | .sounds[$k].start == .sounds[$k-1].end] | all' \
    "$tmp/track.json")" true "sounds are contiguous"
expect_eq "$(jq '.sounds[-1].end == .duration and .sounds[0].start == 0' "$tmp/track.json")" true \
    "sounds cover the duration"
expect_eq "$(jq '(.frames | length) == ((.duration * .fps + 1e-9) | floor) + 1' "$tmp/track.json")" \
    true "frame count"
expect_eq "$(jq '[.frames | to_entries[] | (.value.t - .key / 30 | fabs) < 1e-12] | all' \
    "$tmp/track.json")" true "frame times k/fps"
expect_eq "$(jq '. as $d | [.frames[] | . as $f | $d.sounds[$f.sound] |
    .start <= $f.t and ($f.t < .end or $f.t == $d.duration)] | all' "$tmp/track.json")" true \
    "each frame's sound is active at its time"
expect_eq "$(jq '. as $d | [.frames[] | (.muscles | keys_unsorted) == $d.muscles] | all' \
    "$tmp/track.json")" true "every frame lists every muscle"
expect_eq "$(jq '[.frames[].muscles[] | has("alpha0","beta0","r0")] | all' "$tmp/track.json")" \
    true "muscle amplitude fields"
expect_eq "$(jq '[.frames[].landmarks | has("mouth_open","mouth_width","protrusion")] | all' \
    "$tmp/track.json")" true "landmark fields"
expect_eq "$(jq '[.frames[] | has("net")] | any' "$tmp/track.json")" false "no net unless asked"
expect_eq "$(jq '.frames[0].muscles | [.[] | .alpha0, .beta0, .r0] | map(. == 0) | all' \
    "$tmp/track.json")" true "the first frame is at rest"
expect_eq "$(jq '[.frames[].muscles[] | .alpha0, .beta0, .r0] | map(. != 0) | any' \
    "$tmp/track.json")" true "the face moves"
[ -s "$tmp/err" ] && fail "unexpected reports: $(cat "$tmp/err")"

# 2. --net adds nu*nv points per frame.
say --net --fps 5 "мир" >"$tmp/net.json" || fail "say --net exited $?"
expect_eq "$(jq "[.frames[].net | length == $net_size] | all" "$tmp/net.json")" true "net size"
expect_eq "$(jq '[.frames[].net[] | length == 3] | all' "$tmp/net.json")" true "net points"

# 3. CSV: a header and one row a frame, every row as wide as the header.
say --format csv "Привет, мир!" >"$tmp/track.csv" || fail "say --format csv exited $?"
header=$(head -n 1 "$tmp/track.csv")
case "$header" in
    t,sound,key,*,mouth_open,mouth_width,protrusion) ;;
    *) fail "CSV header: $header" ;;
esac
muscles=$(jq '.muscles | length' "$tmp/track.json")
expect_eq "$(awk -F, '{print NF}' "$tmp/track.csv" | sort -u)" "$((3 + 3 * muscles + 3))" \
    "CSV columns"
expect_eq "$(($(wc -l <"$tmp/track.csv") - 1))" "$(jq '.frames | length' "$tmp/track.json")" \
    "CSV rows"
expect_eq "$(sed -n 2p "$tmp/track.csv" | cut -d, -f1-3)" "0,0,rest" "first CSV row"

# 4. -o writes the file (atomically: nothing else is left in the directory).
mkdir "$tmp/out"
say "мир" -o "$tmp/out/mir.json" 2>"$tmp/err" || fail "say -o exited $?"
grep -q "wrote $tmp/out/mir.json" "$tmp/err" || fail "no summary: $(cat "$tmp/err")"
jq empty "$tmp/out/mir.json" || fail "-o output is not JSON"
expect_eq "$(ls -A "$tmp/out")" "mir.json" "only the track in the output directory"
say "мир" -o "$tmp/no-such-dir/x.json" 2>"$tmp/err"
expect_eq "$?" 3 "unwritable output exit code"
grep -q "cannot write $tmp/no-such-dir/x.json" "$tmp/err" || fail "unwritable: $(cat "$tmp/err")"

# 5. Files and stdin; reports carry file:line:column and never stop the track.
printf 'мир\nм%%р 12\n' >"$tmp/text.txt"
say -f "$tmp/text.txt" >"$tmp/file.json" 2>"$tmp/err" || fail "say -f exited $?"
grep -q "^articula say: $tmp/text.txt:2:2: byte 9: no pose for '%' (U+0025) in 'м%р'" "$tmp/err" ||
    fail "report with line:column and the word: $(cat "$tmp/err")"
grep -q "^articula say: $tmp/text.txt:2:5: byte 13: the number '12' is not spoken" "$tmp/err" ||
    fail "a number is said not to be spoken: $(cat "$tmp/err")"
expect_eq "$(printf 'мир' | say - | jq -r '[.sounds[] | select(.kind == "letter") | .key] | join("")')" \
    "мир" "TEXT - reads stdin"
expect_eq "$(printf 'мир' | say -f - | jq '.sounds | length')" 5 "-f - reads stdin"

# 6. Empty text: a short rest-only track.
say "" >"$tmp/empty.json" || fail "empty text exited $?"
expect_eq "$(jq -r '[.sounds[].kind] | join(" ")' "$tmp/empty.json")" "rest rest" "empty sounds"
expect_eq "$(jq '.duration' "$tmp/empty.json")" 0.4 "empty duration"
expect_eq "$(jq '.frames | length' "$tmp/empty.json")" 13 "empty frames"

# 7. Invalid UTF-8: exit 1 naming the byte (and line:column); --lenient replaces and reports.
printf 'мир\nм\x80р' >"$tmp/bad.txt"
say -f "$tmp/bad.txt" >"$tmp/out.json" 2>"$tmp/err"
expect_eq "$?" 1 "invalid UTF-8 exit code"
grep -q "$tmp/bad.txt:2:2: invalid UTF-8 at byte 9: unexpected continuation byte 0x80" "$tmp/err" ||
    fail "invalid UTF-8 message: $(cat "$tmp/err")"
say --lenient -f "$tmp/bad.txt" >"$tmp/lenient.json" 2>"$tmp/err" || fail "--lenient exited $?"
grep -q "byte 9: invalid UTF-8: unexpected continuation byte 0x80" "$tmp/err" ||
    fail "lenient report: $(cat "$tmp/err")"
jq empty "$tmp/lenient.json" || fail "lenient track is not JSON"

# 8. An invalid library: its own errors, exit 1.
printf '{"format_version": 1,' >"$tmp/broken.json"
"$articula" say --library "$tmp/broken.json" "мир" >/dev/null 2>"$tmp/err"
expect_eq "$?" 1 "invalid library exit code"
grep -q "broken.json" "$tmp/err" || fail "library error names the file: $(cat "$tmp/err")"

# 9. Options: blends, rate, pauses; bad usage exits 2.
for blend in linear eased hold dominance; do
    expect_eq "$(say --blend $blend "мир" | jq -r .blend)" $blend "--blend $blend"
done
expect_eq "$(say --rate 2 --padding 0 "мир" | jq '.duration')" 0.3 "--rate 2 (3 x 0.1 s)"
expect_eq "$(say --pause-word 1 --padding 0 "м м" | jq '.sounds[1].end')" 1.2 "--pause-word"
say "мир" -f "$tmp/text.txt" >/dev/null 2>&1
expect_eq "$?" 2 "TEXT and -f together"
say >/dev/null 2>&1
expect_eq "$?" 2 "no text"
say --blend cubic "мир" >/dev/null 2>&1
expect_eq "$?" 2 "unknown blend"
say --net --format csv "мир" >/dev/null 2>&1
expect_eq "$?" 2 "--net with CSV"
say --fps 0 "мир" >/dev/null 2>&1
expect_eq "$?" 2 "--fps 0"

finish
