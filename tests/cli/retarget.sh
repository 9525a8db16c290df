#!/usr/bin/env bash
# articula retarget: poses move onto another head of the same net size; other sizes refused.
set -u
articula=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
ru="$src/poses/ru.json"
# Another head of the same size: ru's head with every radius 5% larger.
jq '.head.net |= map(map(.[2] *= 1.05))' "$ru" > "$tmp/big.json"
"$articula" validate "$tmp/big.json" >/dev/null 2>&1 || fail "the scaled fixture is valid"
"$articula" retarget "$ru" "$tmp/big.json" -o "$tmp/out.json" >/dev/null || fail "retarget failed"
"$articula" validate "$tmp/out.json" >/dev/null 2>&1 || fail "the result validates"
[ "$(jq '.poses | length' "$tmp/out.json")" = "$(jq '.poses | length' "$ru")" ] || fail "poses kept"
a=$(jq '.head.net[10][20][2]' "$tmp/out.json"); b=$(jq '.head.net[10][20][2]' "$tmp/big.json")
awk -v a="$a" -v b="$b" 'BEGIN { exit !(a - b < 1e-8 && b - a < 1e-8) }' || fail "the new head is used ($a vs $b)"
"$articula" retarget "$ru" "$src/tests/data/speech/privet.json" -o "$tmp/bad.json" 2>"$tmp/err"
[ $? = 1 ] || fail "different net sizes must exit 1"
grep -q "net" "$tmp/err" || fail "the error says why: $(cat "$tmp/err")"
[ -e "$tmp/bad.json" ] && fail "nothing written on failure"
echo "retarget CLI: ok"
