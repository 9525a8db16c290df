#!/usr/bin/env bash
# Cue exports of real speech keep what matters (issue 21; engine/speech/cue_rules.hpp): on two
# LibriVox clips (tests/data/speech/librivox), every closure (A) lasts a 24-fps frame in the
# JSON, the Moho .dat keys as many closures as the JSON holds (none lost to a shorter cue in
# its frame), no other shape lasts less than a frame, and the count printed is the count
# written; the silences of 0.1 s and more (read off the waveform: 0880 0.04-0.26, 0.97-1.15,
# 2.82-2.99 s; 0930 0-0.24, 3.07-3.19 s) show rest (X), not a mouth left open. --fps 12 makes the frame, and so the shortest closure, twice as long.
source "$(dirname "$0")/common.bash" "$@"
need jq
data=$src/tests/data/speech/librivox
for clip in 0880 0930; do
    args=(--audio "$data/$clip.wav" -f "$data/$clip.txt" --voice en)
    "$articula" export "${args[@]}" --format rhubarb-json -o "$tmp/$clip.json" 2> "$tmp/err" ||
        fail "$clip json: exit $? ($(cat "$tmp/err"))"
    printed=$(sed -n 's/.*wrote .* (\([0-9]*\) rhubarb cues.*/\1/p' "$tmp/err")
    expect_eq "$printed" "$(jq '.mouthCues | length' "$tmp/$clip.json")" "$clip: cues printed = written"
    closures=$(jq '[.mouthCues[] | select(.value == "A")] | length' "$tmp/$clip.json")
    [ "$closures" -ge 1 ] || fail "$clip: no closure at all"
    # Closures keep a whole frame after the files' rounding to 0.01 s; other shapes are a
    # frame long before it (so at most a centisecond less in the file).
    short=$(jq '[.mouthCues[] | select(.value == "A" and .end - .start < 1/24 - 0.001)] | length' "$tmp/$clip.json")
    expect_eq "$short" 0 "$clip: closures shorter than a 24-fps frame"
    short=$(jq '[.mouthCues[] | select(.end - .start < 1/24 - 0.01 - 0.001)] | length' "$tmp/$clip.json")
    expect_eq "$short" 0 "$clip: cues shorter than a 24-fps frame"
    "$articula" export "${args[@]}" --format dat -o "$tmp/$clip.dat" 2> "$tmp/err" ||
        fail "$clip dat: exit $?"
    expect_eq "$(grep -c ' A$' "$tmp/$clip.dat")" "$closures" "$clip: closures keyed in the dat"
    printed=$(sed -n 's/.*wrote .* (\([0-9]*\) rhubarb cues.*/\1/p' "$tmp/err")
    expect_eq "$printed" "$(($(wc -l < "$tmp/$clip.dat") - 2))" "$clip: dat keys printed = written"
    "$articula" export "${args[@]}" --format rhubarb-json --fps 12 -o "$tmp/$clip.12.json" 2>/dev/null
    short=$(jq '[.mouthCues[] | select(.value == "A" and .end - .start < 1/12 - 0.001)] | length' \
        "$tmp/$clip.12.json")
    expect_eq "$short" 0 "$clip: closures shorter than a 12-fps frame with --fps 12"
done
# The alignment's low-confidence spans reach the JSON cues (metadata.lowConfidence), as in the
# take (alignment.low_confidence); a text export has none (the README's layout stays). DTW's
# (PocketSphinx's path flags none).
"$articula" export --audio "$data/0880.wav" -f "$data/0880.txt" --voice en --aligner dtw \
    --format rhubarb-json -o "$tmp/0880.dtw.json" 2>/dev/null
spans=$(jq '.metadata.lowConfidence | length' "$tmp/0880.dtw.json")
[ "$spans" -ge 1 ] || fail "0880: no metadata.lowConfidence in the JSON cues"
jq -e '[.metadata.lowConfidence[] | select(.end < .start)] | length == 0' "$tmp/0880.dtw.json" >/dev/null ||
    fail "0880: a low-confidence span ends before it starts"
"$articula" export "мама" --format rhubarb-json 2>/dev/null | jq -e '.metadata | has("lowConfidence") | not' >/dev/null ||
    fail "a text export has lowConfidence"
shape_at() { jq -r --argjson t "$2" '.mouthCues[] | select(.start <= $t and $t < .end) | .value' "$1"; }
for t in 0.15 1.06 2.90; do expect_eq "$(shape_at "$tmp/0880.json" $t)" X "0880: silence at $t s"; done
for t in 0.12 3.13; do expect_eq "$(shape_at "$tmp/0930.json" $t)" X "0930: silence at $t s"; done

# Without a transcript (English): PocketSphinx's language model gives the words, which are
# then aligned; the mouth rests in the silences and talks in the speech.
"$articula" export --audio "$data/0930.wav" --voice en --format rhubarb-json -o "$tmp/heard.json" \
    2> "$tmp/err" || fail "export without a transcript: exit $? ($(cat "$tmp/err"))"
grep -q 'recognised "he might even have been made .*himself" (PocketSphinx)' "$tmp/err" ||
    fail "no transcript: not recognised: $(cat "$tmp/err")"
grep -q ROUGH "$tmp/err" && fail "no transcript, English: still ROUGH"
for t in 0.12 3.13; do expect_eq "$(shape_at "$tmp/heard.json" $t)" X "no transcript: silence at $t s"; done
[ "$(shape_at "$tmp/heard.json" 1.5)" != X ] || fail "no transcript: rest in the middle of 'made'"
"$articula" align "$data/0930.wav" --voice en > "$tmp/heard.tsv" 2>/dev/null || fail "align without a transcript: exit $?"
grep -q $'^word\t.*\tamiable\t' "$tmp/heard.tsv" || fail "align without a transcript: no recognised words"
finish
