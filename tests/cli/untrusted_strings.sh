#!/usr/bin/env bash
# Text from files is shown, never obeyed (issue 13, "untrusted strings"): a library whose
# name, keys or fields hold terminal escapes (ESC, the 8-bit CSI), bidi overrides or bytes
# that are not UTF-8, and a text with them, give output where each is written as an escape
# (\x1b, \u009b, \u202e) on stdout and stderr alike, in every command that shows them. No
# path inside a library is followed: the format has no path field, and "$ref" or "include"
# keys are refused as unknown fields, the file they name never read.
# Usage: bash untrusted_strings.sh <path-to-articula> <source-dir>
source "$(dirname "$0")/common.bash" "$@"
lib=$src/tests/data/libraries/small.json

# Writes $tmp/$1.json: the small library changed by the Python statement $2 on `d`.
variant() {
    python3 - "$lib" "$tmp/$1.json" "$2" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
exec(sys.argv[3])
json.dump(d, open(sys.argv[2], "w"), ensure_ascii=False, indent=1)
PY
}
# No ESC, C1 control, bidi override or BEL byte in a file of output.
clean() {
    if LC_ALL=C grep -qP '[\x00-\x08\x0b-\x1f\x7f]|\xc2[\x80-\x9f]|\xe2\x80[\xaa-\xae]|\xe2\x81[\xa6-\xa9]' "$1"; then
        fail "$2: raw control characters in the output: $(od -c "$1" | head -5)"
    fi
}

evil_name=$'\e]0;pwned\a\e[2J\e[31mred\u202Etxt.exe\u009b1m'
variant evil_name "d['name'] = '''$evil_name'''; d['author'] = '\u202e'; d['alphabet'] = d['alphabet'] + '\x1b'"
"$articula" info "$tmp/evil_name.json" >"$tmp/out" 2>"$tmp/err"; rc=$?
[ $rc = 0 ] || fail "info: exit $rc ($(cat "$tmp/err"))"
clean "$tmp/out" "info"
grep -qF 'name:      \x1b]0;pwned\x07\x1b[2J\x1b[31mred\u202etxt.exe\u009b1m' "$tmp/out" ||
    fail "info: the name is not shown escaped: $(grep name: "$tmp/out" | od -c | head)"
grep -qF 'author:    \u202e' "$tmp/out" || fail "info: the author: $(grep author: "$tmp/out")"
grep -qF '(missing: \x1b)' "$tmp/out" || fail "info: the alphabet's letter: $(grep letters: "$tmp/out")"

# A reference to a pose that is refused quotes the key, escaped; so does an unknown field.
variant evil_key "d['aliases']['ы'] = '\x1b[31mа'; d['poses'][2]['\u202eevil'] = 1; d['\x9b2J'] = 0"
for cmd in validate info "say мама --library" "render --contact-sheet --size 32x32 -o $tmp/x.png --library"; do
    $articula $cmd "$tmp/evil_key.json" >"$tmp/out" 2>"$tmp/err"; rc=$?
    [ $rc = 1 ] || fail "$cmd evil_key: exit $rc, expected 1 ($(cat "$tmp/err"))"
    clean "$tmp/err" "$cmd evil_key (stderr)"
    clean "$tmp/out" "$cmd evil_key (stdout)"
    grep -qF '\x1b[31mа' "$tmp/err" || fail "$cmd evil_key: the key is not quoted escaped: $(cat "$tmp/err")"
    grep -qF 'unknown field "\u202eevil"' "$tmp/err" || fail "$cmd evil_key: the field: $(cat "$tmp/err")"
    grep -qF '/\u009b2J' "$tmp/err" || fail "$cmd evil_key: the top-level field: $(cat "$tmp/err")"
done

# Bytes that are not UTF-8 in a key (the file is refused, the bytes shown as \xNN).
python3 - "$lib" "$tmp/bad_bytes.json" <<'PY'
import sys
t = open(sys.argv[1], "rb").read().replace(b'"name"', b'"na\xff\x1bme"', 1)
open(sys.argv[2], "wb").write(t)
PY
"$articula" validate "$tmp/bad_bytes.json" >"$tmp/out" 2>"$tmp/err"; rc=$?
[ $rc = 1 ] || fail "validate bad_bytes: exit $rc"
clean "$tmp/err" "validate bad_bytes"

# A text with terminal escapes: the report names the characters.
printf 'ма\033[2Jма\xe2\x80\xaeма\xc2\x9b' >"$tmp/evil.txt"
"$articula" say --file "$tmp/evil.txt" --library "$lib" -o "$tmp/t.json" >"$tmp/out" 2>"$tmp/err"; rc=$?
[ $rc = 0 ] || fail "say evil text: exit $rc ($(cat "$tmp/err"))"
clean "$tmp/err" "say evil text"
grep -qF 'U+001B' "$tmp/err" && grep -qF 'U+202E' "$tmp/err" && grep -qF 'U+009B' "$tmp/err" ||
    fail "say evil text: the report does not name the characters: $(cat "$tmp/err")"

# No path inside a library is followed: "$ref" and "include" are unknown fields, and the
# file they name is never opened (a FIFO there would block the loader).
mkfifo "$tmp/trap.fifo"
variant with_ref "d['\$ref'] = '$tmp/trap.fifo'; d['poses'][0]['include'] = '$tmp/trap.fifo'; d['head']['\$ref'] = 'file://$tmp/trap.fifo'"
timeout 10 "$articula" validate "$tmp/with_ref.json" >"$tmp/out" 2>"$tmp/err"; rc=$?
[ $rc = 1 ] || fail "validate \$ref: exit $rc, expected 1 ($(cat "$tmp/err"))"
for field in '/$ref' '/poses/0/include' '/head/$ref'; do
    parent=${field%/*}
    name=${field##*/}
    grep -qF "unknown field \"$name\"" "$tmp/err" && grep -qF "with_ref.json: ${parent:-}" "$tmp/err" ||
        fail "validate \$ref: $field not refused: $(cat "$tmp/err")"
done

finish
