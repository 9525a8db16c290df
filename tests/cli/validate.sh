#!/usr/bin/env bash
# articula validate / info / merge: exit codes (0 valid, 1 invalid, 2 usage), messages that
# name the file and the place, coverage, and a merge whose output validates.
# Usage: bash validate.sh <path-to-articula> <source-dir>
source "$(dirname "$0")/common.bash" "$@"
data=$src/tests/data/libraries

# A valid file: exit 0, "ok" on stdout, nothing on stderr.
"$articula" validate "$data/small.json" >"$tmp/out" 2>"$tmp/err"; rc=$?
[ $rc = 0 ] || fail "valid library: exit $rc, expected 0"
grep -qx "$data/small.json: ok (4 poses, 3 muscles)" "$tmp/out" || fail "ok line: $(cat "$tmp/out")"
[ -s "$tmp/err" ] && fail "valid library printed on stderr: $(cat "$tmp/err")"

# An invalid file among valid ones: exit 1, each problem on stderr, valid ones still ok.
cd "$data/broken"
"$articula" validate sigma_not_positive.json ../small.json >"$tmp/out" 2>"$tmp/err"; rc=$?
[ $rc = 1 ] || fail "invalid library: exit $rc, expected 1"
grep -qx "sigma_not_positive.json: /muscles/0/sigma: must be > 0, got -1" "$tmp/err" \
  || fail "sigma message: $(cat "$tmp/err")"
grep -qx "sigma_not_positive.json: /poses/2/muscles/jaw/sigma: must be > 0, got 0" "$tmp/err" \
  || fail "all problems are reported, not just the first"
grep -qx "../small.json: ok (4 poses, 3 muscles)" "$tmp/out" || fail "valid file after an invalid one"
cd - >/dev/null

"$articula" validate "$data/broken/syntax_missing_colon.json" 2>"$tmp/err" >/dev/null; rc=$?
[ $rc = 1 ] || fail "syntax error: exit $rc"
grep -q "syntax_missing_colon.json:3:10: syntax error: unexpected string literal; expected ':'" \
  "$tmp/err" || fail "syntax error with line:column: $(cat "$tmp/err")"

"$articula" validate "$tmp/nothing.json" 2>"$tmp/err" >/dev/null; rc=$?
[ $rc = 1 ] || fail "missing file: exit $rc"
grep -qx "$tmp/nothing.json: cannot open: No such file or directory" "$tmp/err" \
  || fail "missing file message: $(cat "$tmp/err")"

# Every broken fixture is refused.
for f in "$data"/broken/*.json; do
  "$articula" validate "$f" >/dev/null 2>&1; rc=$?
  [ $rc = 1 ] || fail "$(basename "$f"): exit $rc, expected 1"
done

# Usage errors: exit 2.
"$articula" validate >/dev/null 2>&1; rc=$?; [ $rc = 2 ] || fail "no FILE: exit $rc, expected 2"
"$articula" validate --bogus "$data/small.json" >/dev/null 2>&1; rc=$?
[ $rc = 2 ] || fail "unknown option: exit $rc, expected 2"

# `articula validate poses/*.json` passes: the libraries are ok, the schema is skipped.
"$articula" validate "$src"/poses/*.json >"$tmp/out" 2>"$tmp/err" || fail "shipped: $(cat "$tmp/err")"
grep -qx "$src/poses/schema.json: skipped (a JSON Schema, not a pose library)" "$tmp/out" \
  || fail "schema.json is skipped: $(cat "$tmp/out")"
[ -s "$tmp/err" ] && fail "shipped libraries printed on stderr: $(cat "$tmp/err")"
for f in "$src"/poses/*.json; do
  [ "$(basename "$f")" = schema.json ] && continue
  grep -q "^$f: ok (" "$tmp/out" || fail "$(basename "$f") is not reported ok"
done

# info: coverage of the alphabet, muscles, net.
sed 's/"alphabet": "аоьы"/"alphabet": "аобьыв"/' "$data/small.json" >"$tmp/partial.json"
"$articula" info "$tmp/partial.json" >"$tmp/out" 2>"$tmp/err" || fail "info failed: $(cat "$tmp/err")"
grep -q "^letters:   4/6 of the alphabet covered (missing: б в)$" "$tmp/out" \
  || fail "coverage line: $(grep letters "$tmp/out")"
grep -q "^net:       8 x 5 control points, orders 4 x 4$" "$tmp/out" || fail "net line"
grep -q "corner_right  centre (2, 3.5)  sigma 1  columns 1..4  mirror of corner_left" "$tmp/out" \
  || fail "mirror muscle line: $(cat "$tmp/out")"
grep -q "^aliases:   ы -> а$" "$tmp/out" || fail "aliases line"
"$articula" info --json "$tmp/partial.json" >"$tmp/info.json" || fail "info --json failed"
if command -v jq >/dev/null; then
  [ "$(jq -c .letters "$tmp/info.json")" = '{"alphabet":6,"covered":4,"missing":["б","в"]}' ] \
    || fail "json letters: $(jq -c .letters "$tmp/info.json")"
  [ "$(jq -c .net "$tmp/info.json")" = '{"nu":8,"nv":5,"order":[4,4]}' ] || fail "json net"
  [ "$(jq -r '.muscles[2].mirror_of' "$tmp/info.json")" = corner_left ] || fail "json mirror"
else
  grep -q '"covered": 4' "$tmp/info.json" || fail "json coverage"
fi
"$articula" info "$data/broken/missing_head.json" >/dev/null 2>"$tmp/err"; rc=$?
[ $rc = 1 ] || fail "info of an invalid file: exit $rc"
grep -q "missing_head.json: /head: required field is missing" "$tmp/err" || fail "info error message"

# merge: keep and replace, the output validates; an invalid input writes nothing.
sed 's/"key": "о"/"key": "у"/; s/"beta0": -0.6/"beta0": -0.7/' "$data/small.json" >"$tmp/other.json"
"$articula" merge "$data/small.json" "$tmp/other.json" -o "$tmp/merged.json" >"$tmp/out" 2>"$tmp/err" \
  || fail "merge failed: $(cat "$tmp/err")"
grep -qx "added (1): у" "$tmp/out" || fail "merge added: $(cat "$tmp/out")"
grep -qx "kept (3): rest а ь" "$tmp/out" || fail "merge kept: $(cat "$tmp/out")"
"$articula" validate "$tmp/merged.json" >/dev/null || fail "merged library does not validate"
grep -q '"beta0": -0.6' "$tmp/merged.json" || fail "keep kept the original а"
"$articula" merge "$data/small.json" "$tmp/other.json" -o "$tmp/replaced.json" \
  --on-conflict replace >"$tmp/out" 2>&1 || fail "merge --on-conflict replace failed"
grep -qx "replaced (3): rest а ь" "$tmp/out" || fail "merge replaced: $(cat "$tmp/out")"
grep -q '"beta0": -0.7' "$tmp/replaced.json" || fail "replace took the imported а"
"$articula" merge "$data/small.json" "$tmp/other.json" -o "$tmp/x.json" --on-conflict maybe \
  >/dev/null 2>&1; rc=$?
[ $rc = 2 ] || fail "bad --on-conflict: exit $rc, expected 2"
sed 's/"nu": 8/"nu": 7/' "$data/small.json" >"$tmp/seven.json"
"$articula" merge "$data/small.json" "$tmp/seven.json" -o "$tmp/never.json" >/dev/null 2>"$tmp/err"
rc=$?
[ $rc = 1 ] || fail "merge of an invalid library: exit $rc, expected 1"
[ -e "$tmp/never.json" ] && fail "a failed merge wrote its output"

finish
