#!/usr/bin/env bash
# The voice picks the library (issue 21, "defaults that cannot be silently wrong"): without
# --library, --voice/--language en lip-syncs with poses/en.json (uk, ru alike); a library whose
# language is not the voice's is refused naming both, --force uses it anyway; --language is
# --voice wherever a voice is taken (align, say, render, export).
source "$(dirname "$0")/common.bash" "$@"
clip=$src/tests/data/speech/librivox/0880.wav
text=$(cat "$src/tests/data/speech/librivox/0880.txt")

# say --audio: the track names the library it used.
"$articula" say --audio "$clip" --text "$text" --voice en -o "$tmp/en.json" 2> "$tmp/err" ||
    fail "say --voice en: exit $? ($(cat "$tmp/err"))"
# The track's "library" is the library's name: "English, General American (default head)" is poses/en.json's.
expect_eq "$(jq -r .library "$tmp/en.json")" "English, General American (default head)" "say --voice en picks"
"$articula" say --audio "$clip" --text "$text" --language en -o "$tmp/lang.json" 2> "$tmp/err" ||
    fail "say --language en: exit $?"
cmp -s "$tmp/en.json" "$tmp/lang.json" || fail "say: --language en differs from --voice en"
for lang in uk:Ukrainian ru:Russian; do
    "$articula" say "мама" --voice ${lang%:*} -o "$tmp/x.json" 2> "$tmp/err" ||
        fail "say --voice ${lang%:*}: exit $? ($(cat "$tmp/err"))"
    expect_eq "$(jq -r '.library' "$tmp/x.json")" "${lang#*:} (default head)" "say --voice ${lang%:*} picks"
done

# align: the English library's espeak voice en-us is not the Russian letter rules: the
# phonemes are eSpeak English ones and the words are there, with --voice or --language.
for flag in --voice --language; do
    "$articula" align "$clip" --text "$text" $flag en --format json > "$tmp/a.json" 2> "$tmp/err" ||
        fail "align $flag en: exit $?"
    expect_eq "$(jq '.alignment.words | length' "$tmp/a.json")" 8 "align $flag en: words"
done

# A mismatch is refused, naming the library file, both languages and the way out.
for cmd in "align $clip" "say --audio $clip -o $tmp/x.json" "export --audio $clip --format rhubarb-tsv" \
           "render --audio $clip --size 32x32 -o $tmp/x.mp4"; do
    # shellcheck disable=SC2086
    "$articula" $cmd --text "$text" --language en --library "$src/poses/ru.json" > /dev/null 2> "$tmp/err"
    code=$?
    expect_eq "$code" 1 "${cmd%% *} ru library + en voice: exit"
    grep -q 'poses/ru.json: the library is for language "ru", the voice "en" speaks "en": give --library poses/en.json, or --force' "$tmp/err" ||
        fail "${cmd%% *}: the refusal names both: $(cat "$tmp/err")"
done
"$articula" say "hello" --voice en --library "$src/poses/uk.json" -o "$tmp/x.json" 2> "$tmp/err"
expect_eq "$?" 1 "say uk library + en voice: exit"
"$articula" align "$clip" --text "$text" --voice en --library "$src/poses/ru.json" --force \
    > "$tmp/forced.tsv" 2> "$tmp/err" || fail "--force: exit $? ($(cat "$tmp/err"))"
grep -q '^word' "$tmp/forced.tsv" || fail "--force: no words"
# A voice with a variant or region is its language; a language without a shipped library
# falls back to ru.json, which is refused for it.
"$articula" align "$clip" --text "$text" --voice en-us+f4 > /dev/null 2> "$tmp/err" ||
    fail "--voice en-us+f4: exit $? ($(cat "$tmp/err"))"
"$articula" align "$clip" --text "$text" --voice de > /dev/null 2> "$tmp/err"
expect_eq "$?" 1 "--voice de without a German library: exit"
grep -q 'the voice "de" speaks "de": give a library for "de", or --force' "$tmp/err" ||
    fail "--voice de: $(cat "$tmp/err")"
finish
