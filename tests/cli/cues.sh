#!/usr/bin/env bash
# Lip-sync cue files through the CLI (docs/CUES.md): articula export --format dat|rhubarb-*
# writes what Moho and Rhubarb users' tools read; say/render --cues read them (and Papagayo's
# .pgo, our START END KEY lines) back onto the same shapes at the same times; bad files and
# libraries without a cue map fail with file:line:column, bad usage with exit 2.
# Usage: bash cues.sh <path-to-articula> <source-dir>
source "$(dirname "$0")/common.bash" "$@"
need jq
text="Мама мыла раму"

# 1. Every format is written, atomically to a file or to stdout.
for f in dat rhubarb-tsv rhubarb-json rhubarb-xml; do
    "$articula" export "$text" --format "$f" -o "$tmp/m.$f" 2>"$tmp/err" ||
        fail "export --format $f exited $? ($(cat "$tmp/err"))"
done
expect_eq "$(head -1 "$tmp/m.dat")" "MohoSwitch1" "dat header"
expect_eq "$(sed -n 2p "$tmp/m.dat")" "1 X" "dat starts at frame 1 at rest"
expect_eq "$(head -2 "$tmp/m.rhubarb-tsv" | tr '\t' ' ' | paste -sd'|')" "0.00 X|0.20 A" "tsv (мама: м is A)"
expect_eq "$(jq -r '[.mouthCues[].value] | join("")' "$tmp/m.rhubarb-json")" "XADADXABHDXBDAFX" \
    "json shapes of Мама мыла раму"
expect_eq "$(jq '.metadata.duration' "$tmp/m.rhubarb-json")" "2.96" "json duration"
grep -q '<mouthCue start="0.20" end="0.40">A</mouthCue>' "$tmp/m.rhubarb-xml" || fail "xml cue"
"$articula" export "$text" --format dat --preston-blair --dat-fps 30 > "$tmp/pb.dat" 2>/dev/null
expect_eq "$(sed -n 3p "$tmp/pb.dat")" "7 MBP" "Preston Blair names at 30 fps (0.2 s = frame 7)"
"$articula" export "$text" --format rhubarb-json --mouth-set oculus > "$tmp/oc.json" 2>/dev/null
expect_eq "$(jq -r '[.mouthCues[].value] | join(" ")' "$tmp/oc.json")" \
    "sil PP aa PP aa sil PP ih nn aa sil RR aa PP ou sil" "oculus visemes"

# A glTF of a cue file is named after the file, not after its bytes (Blender's action name).
"$articula" export --cues "$tmp/m.rhubarb-tsv" --format gltf -o "$tmp/cues.gltf" 2>/dev/null ||
    fail "export --cues to glTF"
expect_eq "$(jq -r '.animations[0].name' "$tmp/cues.gltf")" "m" "the cue file's glTF animation name"

# 2. Read back: the track from each file has the same shapes at the same times.
"$articula" say "$text" > "$tmp/ours.json" 2>/dev/null
for f in rhubarb-tsv rhubarb-json rhubarb-xml dat; do
    "$articula" say --cues "$tmp/m.$f" -o "$tmp/back.json" 2>"$tmp/err" ||
        fail "say --cues m.$f exited $? ($(cat "$tmp/err"))"
    "$articula" export --cues "$tmp/m.$f" --format rhubarb-json -o "$tmp/again.json" 2>/dev/null ||
        fail "export --cues m.$f"
    tolerance=0.005
    [ "$f" = dat ] && tolerance=0.042
    jq -e --slurpfile a "$tmp/again.json" --argjson tol "$tolerance" \
        '[.mouthCues, $a[0].mouthCues] | (.[0] | length) == (.[1] | length) and
         ([transpose[] | (.[0].value == .[1].value) and ((.[0].start - .[1].start) | fabs) <= $tol] | all)' \
        "$tmp/m.rhubarb-json" >/dev/null || fail "m.$f: the shapes or times changed on the way back"
done
expect_eq "$(jq -r '[.sounds[] | select(.kind == "letter") | .key] | join(" ")' "$tmp/back.json")" \
    "м а м а м с л а с а м у" "the dat's shapes as the representative poses (ы is B, read as с)"

# 3. Other tools' files: Papagayo's project, Rhubarb's README example, our own keys.
printf 'lipsync version 1\nhi.wav\n24\n48\n1\n\tVoice 1\n\thi\n\t1\n\t\thi\n\t\t0\n\t\t23\n\t\t1\n\t\t\thi 0 11 2\n\t\t\t\t0 AI\n\t\t\t\t6 E\n' > "$tmp/hi.pgo"
"$articula" say --cues "$tmp/hi.pgo" -o "$tmp/pgo.json" 2>/dev/null || fail "say --cues .pgo"
expect_eq "$(jq -r '[.sounds[] | .key + "@" + (.start | tostring)] | join(" ")' "$tmp/pgo.json")" \
    "а@0 э@0.25 rest@1" "pgo: AI then E (Preston Blair's, Rhubarb's C) then rest to the end"
printf '0.00\tX\n0.05\tD\n0.27\tC\n0.31\tB\n0.43\tX\n0.47\tX\n' > "$tmp/hi.tsv"
"$articula" say --cues "$tmp/hi.tsv" -o "$tmp/hi.json" 2>/dev/null || fail "say --cues README tsv"
expect_eq "$(jq '.duration' "$tmp/hi.json")" "0.47" "README example: no padding, the file's length"
expect_eq "$(jq -r '.blend' "$tmp/hi.json")" "hold" "cues are held by default"
printf '0 0.2 м\n0.2 0.4 а\n' > "$tmp/keys.tsv"
"$articula" say --cues "$tmp/keys.tsv" --blend linear --padding 0.1 -o "$tmp/keys.json" 2>/dev/null
expect_eq "$(jq -r '[.sounds[] | .key] | join(" ")' "$tmp/keys.json")" "rest м а rest" "our keys, padded"

# 4. Errors: located, exit 1; usage, exit 2.
printf '0.00\tX\n0.10\tQ\n' > "$tmp/bad.tsv"
"$articula" say --cues "$tmp/bad.tsv" >/dev/null 2>"$tmp/err"
expect_eq "$?" 1 "bad shape exit"
grep -q "bad.tsv:2:6: unknown mouth shape \"Q\"" "$tmp/err" || fail "bad shape message: $(cat "$tmp/err")"
"$articula" say --cues "$tmp/hi.tsv" --library "$src/tests/data/libraries/small.json" >/dev/null 2>"$tmp/err"
expect_eq "$?" 1 "no cue map exit"
grep -q "hi.tsv: the file's cues are rhubarb shapes, and the library has no \"rhubarb\" cue map" "$tmp/err" ||
    fail "no cue map message: $(cat "$tmp/err")"
"$articula" export "ма" --format dat --library "$src/tests/data/libraries/small.json" >/dev/null 2>"$tmp/err"
expect_eq "$?" 1 "export without a cue map exit"
printf '{"rhubarb": {"shapes": {"а": "D"}, "poses": {"A": "а", "B": "а", "C": "а", "D": "а", "E": "о", "F": "о", "G": "а", "H": "а", "X": "rest"}}}' > "$tmp/map.json"
"$articula" export "ао" --format rhubarb-tsv --library "$src/tests/data/libraries/small.json" \
    --cue-map "$tmp/map.json" > "$tmp/small.tsv" 2>"$tmp/err"
expect_eq "$?" 1 "a pose without a shape in the --cue-map"
grep -q 'pose "о" has no rhubarb shape' "$tmp/err" || fail "missing shape message: $(cat "$tmp/err")"
printf '{"rhubarb": {"shapes": {"а": "D", "о": "E"}, "poses": {"A": "а"}}}' > "$tmp/badmap.json"
"$articula" say --cues "$tmp/hi.tsv" --cue-map "$tmp/badmap.json" >/dev/null 2>"$tmp/err"
expect_eq "$?" 1 "bad cue map exit"
grep -q "badmap.json: /rhubarb/poses: every shape needs a pose" "$tmp/err" ||
    fail "bad cue map message: $(cat "$tmp/err")"
"$articula" say "ма" --cues "$tmp/hi.tsv" >/dev/null 2>&1
expect_eq "$?" 2 "TEXT and --cues"
"$articula" say --cues "$tmp/hi.tsv" --rate 2 >/dev/null 2>&1
expect_eq "$?" 2 "--rate with --cues"
"$articula" export "$text" --format dat --preston-blair --mouth-set oculus >/dev/null 2>&1
expect_eq "$?" 2 "--preston-blair with oculus"
"$articula" export "$text" --format mp3 >/dev/null 2>&1
expect_eq "$?" 2 "unknown format"

# 5. render --cues: frames of the face driven by the file (0.47 s at 10 fps: 5 frames).
"$articula" render --cues "$tmp/hi.tsv" --fps 10 --size 64x64 -o "$tmp/f/%03d.png" >/dev/null 2>"$tmp/err" ||
    fail "render --cues exited $? ($(cat "$tmp/err"))"
expect_eq "$(ls "$tmp/f" 2>/dev/null | wc -l)" 5 "render --cues frames"

# 6. render --cues FILE --audio REC: the cue file drives the face, the recording is heard in
# the video (muxed as is, not aligned), as long as the video within a frame.
if command -v ffprobe >/dev/null; then
    "$articula" say "Мама мыла раму" --phonemizer espeak --padding 0 --wav "$tmp/line.wav" \
        -o "$tmp/line.json" 2>"$tmp/err" || fail "say --wav exited $? ($(cat "$tmp/err"))"
    "$articula" export "Мама мыла раму" --phonemizer espeak --padding 0 --format rhubarb-tsv \
        -o "$tmp/line.tsv" 2>"$tmp/err" || fail "export cues exited $? ($(cat "$tmp/err"))"
    "$articula" render --cues "$tmp/line.tsv" --audio "$tmp/line.wav" --fps 10 --size 64x64 \
        -o "$tmp/line.mp4" >/dev/null 2>"$tmp/err" ||
        fail "render --cues --audio exited $? ($(cat "$tmp/err"))"
    grep -q "with the recording" "$tmp/err" || fail "render --cues --audio names the recording"
    streams=$(ffprobe -v error -show_entries stream=codec_type -of csv=p=0 "$tmp/line.mp4" | sort | tr '\n' ' ')
    expect_eq "$streams" "audio video " "render --cues --audio streams"
    durations=($(ffprobe -v error -show_entries stream=duration -of csv=p=0 "$tmp/line.mp4"))
    awk -v a="${durations[0]}" -v b="${durations[1]}" 'BEGIN { d = a - b; exit !(d < 0.1 && d > -0.1) }' ||
        fail "render --cues --audio: stream lengths ${durations[*]} differ by more than a frame"
    "$articula" render --cues "$tmp/line.tsv" --phonemizer espeak -o "$tmp/x.mp4" >/dev/null 2>&1
    expect_eq "$?" 2 "--cues with --phonemizer exit"
fi

finish
