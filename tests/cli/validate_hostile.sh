#!/usr/bin/env bash
# `articula validate` is as strict as the loaders and reads a file once (issue 13, item 6):
# a FIFO and /dev/stdin work, a "$schema" key does not hide a broken library, a NUL byte is
# an error, not the end of the file, and radii that would make the surface overflow are
# refused. Every command gives a broken file the same verdict, naming the file and the field.
# Usage: bash validate_hostile.sh <path-to-articula> <source-dir>
source "$(dirname "$0")/common.bash" "$@"
lib=$src/tests/data/libraries/small.json

# Read once: a FIFO (validate used to open it twice and hang) and a pipe on /dev/stdin.
mkfifo "$tmp/lib.fifo"
cat "$lib" >"$tmp/lib.fifo" &
writer=$!
timeout 10 "$articula" validate "$tmp/lib.fifo" >"$tmp/out" 2>"$tmp/err"; rc=$?
[ $rc = 0 ] || fail "validate FIFO: exit $rc ($(cat "$tmp/err"))"
grep -qx "$tmp/lib.fifo: ok (4 poses, 3 muscles)" "$tmp/out" || fail "validate FIFO: $(cat "$tmp/out")"
kill "$writer" 2>/dev/null
wait "$writer" 2>/dev/null
cat "$lib" | "$articula" validate /dev/stdin >"$tmp/out" 2>"$tmp/err"; rc=$?
[ $rc = 0 ] || fail "cat lib | validate /dev/stdin: exit $rc ($(cat "$tmp/err"))"
grep -qx "/dev/stdin: ok (4 poses, 3 muscles)" "$tmp/out" || fail "validate /dev/stdin: $(cat "$tmp/out")"

# Writes $tmp/$1.json: the small library changed by the Python statement $2 on `d`.
variant() {
    python3 - "$lib" "$tmp/$1.json" "$2" <<'EOF'
import json, sys
d = json.load(open(sys.argv[1]))
exec(sys.argv[3])
json.dump(d, open(sys.argv[2], "w"), ensure_ascii=False, indent=1)
EOF
}
variant schema_key 'del d["format_version"]; d["$schema"] = "https://json-schema.org/draft/2020-12/schema"'
variant huge_r 'd["head"]["net"][0][0][2] = 1e308'
variant tiny_r 'd["head"]["net"][1][2][2] = 1e-300'
variant tiny_sigma 'd["muscles"][0]["sigma"] = 1e-320'
{ cat "$lib"; printf '\0garbage'; } >"$tmp/nul.json"

# Each broken file: the message validate gives (file and place), then every command refuses it.
check_broken() {
    local name=$1 message=$2 file=$tmp/$1.json
    "$articula" validate "$file" >"$tmp/out" 2>"$tmp/err"; rc=$?
    [ $rc = 1 ] || fail "validate $name: exit $rc, expected 1 ($(cat "$tmp/out"))"
    grep -qF "$file$message" "$tmp/err" || fail "validate $name: $(cat "$tmp/err")"
    "$articula" say --library "$file" "а" >/dev/null 2>"$tmp/err"; rc=$?
    [ $rc = 1 ] || fail "say --library $name: exit $rc, expected 1"
    grep -qF "$file$message" "$tmp/err" || fail "say --library $name: $(cat "$tmp/err")"
    "$articula" mesh --library "$file" --su 8 --sv 4 -o "$tmp/$name.obj" 2>"$tmp/err"; rc=$?
    [ $rc = 1 ] || fail "mesh --library $name: exit $rc, expected 1"
    grep -qF "$file$message" "$tmp/err" || fail "mesh --library $name: $(cat "$tmp/err")"
    [ -e "$tmp/$name.obj" ] && fail "mesh --library $name wrote a mesh"
    "$articula" render --library "$file" --size 32x32 -o "$tmp/$name.png" 2>"$tmp/err"; rc=$?
    [ $rc = 1 ] || fail "render --library $name: exit $rc, expected 1"
    grep -qF "$file$message" "$tmp/err" || fail "render --library $name: $(cat "$tmp/err")"
}
check_broken schema_key ": /format_version: required field is missing"
check_broken nul ":"  # the position is checked below
check_broken huge_r ": /head/net/0/0/2: r (distance from the head centre) must be at most 1000, got 1e+308"
check_broken tiny_r ": /head/net/1/2/2: r (distance from the head centre) must be at least 0.001, got 1e-300"
check_broken tiny_sigma ": /muscles/0/sigma: must be at least 0.01 grid steps"
# The library ends with a line break: the NUL is at the start of the line after its last one.
lines=$(wc -l <"$lib")
"$articula" validate "$tmp/nul.json" 2>"$tmp/err" >/dev/null
grep -qxF "$tmp/nul.json:$((lines + 1)):1: syntax error: a NUL byte (JSON text cannot contain one)" \
    "$tmp/err" || fail "NUL position: $(cat "$tmp/err")"

# The schema itself is still skipped, and with it the libraries next to it are checked.
"$articula" validate "$src/poses/schema.json" >"$tmp/out" 2>&1; rc=$?
[ $rc = 0 ] || fail "validate poses/schema.json: exit $rc"
grep -q "skipped (a JSON Schema" "$tmp/out" || fail "schema: $(cat "$tmp/out")"

finish
