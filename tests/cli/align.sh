#!/usr/bin/env bash
# articula align / say --audio / render --audio on an eSpeak recording: timings in TSV and
# JSON, a take file, bad recordings refused naming the file, the ROUGH fallback labelled,
# the track in the recording's time, the video carrying the recording.
set -uo pipefail
bin=${1:?articula binary}
src=${2:?source dir}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if ! eval "$2"; then echo "FAIL: $1"; fail=1; fi; }

text="Hello there, my friend. How are you today?"
espeak-ng -v en+f3 -s 190 -p 70 -w "$tmp/line.wav" "$text" || { echo "espeak-ng CLI missing"; exit 1; }
printf '%s' "$text" > "$tmp/line.txt"

"$bin" align "$tmp/line.wav" -f "$tmp/line.txt" --voice en > "$tmp/out.tsv" 2> "$tmp/err"
check "align exits 0" "[ $? -eq 0 ]"
check "tsv has the 8 words in order" \
  "[ \"\$(awk -F'\t' '\$1==\"word\"{printf \"%s \", \$4}' $tmp/out.tsv)\" = 'Hello there my friend How are you today ' ]"
check "tsv phonemes have increasing starts" \
  "awk -F'\t' '\$1==\"phoneme\"{ if (\$2+0 < last) exit 1; last=\$2+0 }' $tmp/out.tsv"
check "tsv header names the file and voice" "grep -q '^# articula align .*line.wav .* voice en' $tmp/out.tsv"

"$bin" align "$tmp/line.wav" --text "$text" --voice en --format json --take "$tmp/line.take.json" > "$tmp/out.json"
check "json is a take with words" "[ \$(jq '.alignment.words | length' $tmp/out.json) -eq 8 ]"
check "take file written, recording relative" "[ \"\$(jq -r .recording $tmp/line.take.json)\" = line.wav ]"
check "word starts are inside the recording" \
  "jq -e '.alignment.duration as \$d | [.alignment.words[] | select(.start < 0 or .end > \$d)] | length == 0' $tmp/out.json >/dev/null"

# Bad recordings: exit 1, the message names the file.
printf 'not a sound' > "$tmp/bad.wav"
"$bin" align "$tmp/bad.wav" --text "$text" 2> "$tmp/err"
check "unreadable: exit 1" "[ $? -eq 1 ]"
check "unreadable: names the file" "grep -q 'bad.wav: unreadable' $tmp/err"
head -c 30000 "$tmp/line.wav" > "$tmp/cut.wav"
"$bin" align "$tmp/cut.wav" --text "$text" 2> "$tmp/err"
check "truncated: exit 1" "[ $? -eq 1 ]"
check "truncated: says so" "grep -q 'cut.wav: truncated' $tmp/err"
"$bin" say --audio "$tmp/missing.wav" --text "$text" -o "$tmp/t.json" 2> "$tmp/err"
check "say, missing recording: exit 1" "[ $? -eq 1 ]"

# No transcript: ROUGH, labelled.
"$bin" align "$tmp/line.wav" > "$tmp/rough.tsv" 2> "$tmp/err"
check "rough align exits 0" "[ $? -eq 0 ]"
check "rough align is labelled" "grep -q ROUGH $tmp/rough.tsv && grep -q ROUGH $tmp/err"
# say without a transcript, Russian: PocketSphinx's phone loop through the library's eSpeak
# map; without PocketSphinx (--aligner dtw asks for none) the ROUGH fallback, saying so.
"$bin" say --audio "$tmp/line.wav" -o "$tmp/loop.track.json" 2> "$tmp/err"
check "no transcript, Russian: the phone loop" "grep -q 'phone loop' $tmp/err && ! grep -q ROUGH $tmp/err"
"$bin" say --audio "$tmp/line.wav" --aligner dtw -o "$tmp/rough.track.json" 2> "$tmp/err"
check "rough say labelled" "grep -q 'ROUGH audio-only' $tmp/err"

# The aligned track lasts as long as the recording (no padding: the recording's time).
"$bin" say --audio "$tmp/line.wav" -f "$tmp/line.txt" --voice en -o "$tmp/track.json" 2> "$tmp/err"
check "say --audio exits 0" "[ $? -eq 0 ]"
seconds=$(ffprobe -v error -show_entries format=duration -of csv=p=0 "$tmp/line.wav")
check "track duration = recording" \
  "jq -e --argjson s $seconds '(.duration - \$s) | fabs < 0.002' $tmp/track.json >/dev/null"

# The video carries the recording.
"$bin" render --audio "$tmp/line.wav" -f "$tmp/line.txt" --voice en --size 96x96 --fps 10 \
  -o "$tmp/line.mp4" 2> "$tmp/err"
check "render --audio exits 0" "[ $? -eq 0 ]" || cat "$tmp/err"
check "video has an audio stream" \
  "[ \"\$(ffprobe -v error -select_streams a -show_entries stream=codec_type -of csv=p=0 $tmp/line.mp4)\" = audio ]"
check "no temporary files left" "[ \$(ls -A $tmp | grep -c '^\\.') -eq 0 ]"
exit $fail
