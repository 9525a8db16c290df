#!/usr/bin/env bash
# articula mesh / render from the command line: outputs, layout, errors and exit codes.
set -u
articula=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$articula" mesh -o "$tmp/head.obj" --su 20 --sv 10 2>/dev/null || fail "mesh failed"
[ "$(grep -c '^v ' "$tmp/head.obj")" = 200 ] || fail "expected 20*10 vertices"
[ "$(grep -c '^vn ' "$tmp/head.obj")" = 200 ] || fail "expected 200 normals"
[ "$(grep -c '^f ' "$tmp/head.obj")" = $((2 * 20 * 9)) ] || fail "expected 2*su*(sv-1) triangles"
"$articula" mesh --help | grep -q 'vertex i + su\*j is the surface sample at u = i/su' \
  || fail "mesh --help states the vertex layout"

"$articula" mesh -o "$tmp/x.obj" --su 2 >/dev/null 2>&1; [ $? = 2 ] || fail "--su 2 must exit 2"
"$articula" mesh >/dev/null 2>&1; [ $? = 2 ] || fail "missing -o must exit 2"
"$articula" render -o "$tmp/x.png" --view top 2>"$tmp/err"; [ $? = 2 ] || fail "--view top must exit 2"
grep -q "view" "$tmp/err" || fail "the error names --view"
"$articula" render -o "$tmp/x.png" --size 12by3 2>"$tmp/err"; [ $? = 2 ] || fail "bad --size must exit 2"
grep -q "WxH" "$tmp/err" || fail "the size error says what is expected"
"$articula" frobnicate >/dev/null 2>&1; [ $? = 2 ] || fail "unknown command must exit 2"

env -u DISPLAY "$articula" render -o "$tmp/front.png" --size 64x48 2>/dev/null || fail "render failed without X"
head -c 8 "$tmp/front.png" | od -An -c | grep -q 'P   N   G' || fail "not a PNG"
# PNG IHDR width/height
w=$(od -An -tu1 -j16 -N8 "$tmp/front.png" | awk '{print $3*256+$4, $7*256+$8}')
[ "$w" = "64 48" ] || fail "PNG size is $w, expected 64 48"
"$articula" render -o /nonexistent-dir/x.png --size 32x32 2>"$tmp/err"; rc=$?
[ $rc = 3 ] || fail "writing into a missing directory must exit 3 (cannot write), got $rc"
grep -q "/nonexistent-dir/x.png" "$tmp/err" || fail "the write error names the path"
"$articula" render --library /nonexistent.json -o "$tmp/y.png" --size 32x32 2>/dev/null; rc=$?
[ $rc = 1 ] || fail "a missing library is bad input, exit 1, got $rc"
"$articula" render "ма" -o /proc/articula-test/%05d.png 2>/dev/null; rc=$?
[ $rc = 3 ] || fail "frames into an uncreatable directory exit 3 (cannot write), got $rc"
echo "mesh/render CLI: ok"
