#!/usr/bin/env bash
# articula character fit / info on the two real heads (tests/data/heads): the landmarks and
# the fit figures printed, the goal met, a character file that `validate`, `info` and `say`
# take as a library; no face, a bad --part and a bad landmarks file exit 1 with a located message.
source "$(dirname "$0")/common.bash" "$@"
need jq
heads="$src/tests/data/heads"
# This test is the CTest fixture character_fits (tests/CMakeLists.txt): each head is fitted
# once here, checked, and left in $ARTICULA_CHARACTER_FITS for the other character tests
# (character_of, common.bash). ICT is fitted from a copy beside its character file, so the
# mesh path written is relative ("head.obj") and the two can move together.
fits=${ARTICULA_CHARACTER_FITS:-}
if [ -n "$fits" ]; then
    mkdir -p "$fits" && rm -f "$fits/ict.json" "$fits/valid.json"
fi
mkdir -p "$tmp/moved"
cp "$heads/ict-facekit/generic_neutral_mesh.obj" "$tmp/moved/head.obj"
for entry in "ict ict-facekit/generic_neutral_mesh.obj $tmp/moved/head.obj $tmp/moved/head.char.json" \
    "valid valid-avatar/White_M_1_Casual.glb $heads/valid-avatar/White_M_1_Casual.glb $tmp/valid.char.json"; do
    read -r key head mesh out <<<"$entry"
    name=$(basename "$head")
    before=$failures
    if ! "$articula" character fit "$mesh" -o "$out" >"$tmp/fit.txt" 2>"$tmp/err"; then
        fail "character fit $name: $(cat "$tmp/err")"
        continue
    fi
    cat "$tmp/fit.txt"
    for mark in eye_outer_left eye_inner_right mouth_corner_left mouth_corner_right upper_lip lower_lip nose_tip chin; do
        grep -q "^  $mark " "$tmp/fit.txt" || fail "$name: the landmark $mark is printed"
    done
    grep -q "goal mean <= 0.5 %, p95 <= 1.5 %: met" "$tmp/fit.txt" || fail "$name: the fit meets the goal"
    mean=$(jq '.fit.mean_percent' "$out"); p95=$(jq '.fit.p95_percent' "$out")
    awk -v m="$mean" -v p="$p95" 'BEGIN { exit !(m <= 0.5 && p <= 1.5) }' || fail "$name: figures in the file ($mean, $p95)"
    expect_eq "$(jq -r '.format' "$out")" "articula-character" "$name: format"
    expect_eq "$(jq -r '.mesh.sha256' "$out")" "$(sha256sum "$heads/$head" | cut -d' ' -f1)" "$name: the mesh's sha256"
    expect_eq "$(jq '[.parts[] | select(.role == "skin")] | length > 0' "$out")" "true" "$name: a skin part"
    "$articula" character info "$out" >"$tmp/info.txt" 2>&1 || fail "$name: character info: $(cat "$tmp/info.txt")"
    grep -q "fit: mean" "$tmp/info.txt" || fail "$name: info prints the figures"
    "$articula" validate "$out" >"$tmp/v.txt" 2>&1 || fail "$name: validate takes the character file: $(cat "$tmp/v.txt")"
    "$articula" info "$out" >/dev/null 2>"$tmp/err" || fail "$name: info takes the character file: $(cat "$tmp/err")"
    "$articula" say "мама" --library "$out" -o "$tmp/track.json" >/dev/null 2>"$tmp/err" ||
        fail "$name: say takes the character file: $(cat "$tmp/err")"
    if [ -n "$fits" ] && [ "$failures" = "$before" ]; then cp "$out" "$fits/$key.json" || fail "$name: shared"; fi
done

# The mesh path is written relative to the character file, so both can move together.
expect_eq "$(jq -r '.mesh.path' "$tmp/moved/head.char.json")" "head.obj" "relative mesh path"

# --part overrides a role and a landmarks file overrides (one fit for both); an unknown part
# is an error naming it; a bad landmarks file is located.
echo '{"nose_tip": [0, 0.2, 13.1]}' > "$tmp/marks.json"
"$articula" character fit "$heads/ict-facekit/generic_neutral_mesh.obj" --part M_EyeLashes=eyes \
    --landmarks "$tmp/marks.json" -o "$tmp/p.json" >"$tmp/fit.txt" 2>"$tmp/err" ||
    fail "--part M_EyeLashes=eyes --landmarks: $(cat "$tmp/err")"
expect_eq "$(jq -r '.parts[] | select(.material == "M_EyeLashes") | .role' "$tmp/p.json")" "eyes" "--part role saved"
grep -q "nose_tip.*0.2000" "$tmp/fit.txt" || fail "--landmarks nose tip used"
"$articula" character fit "$heads/ict-facekit/generic_neutral_mesh.obj" --part Nope=skin -o "$tmp/x.json" 2>"$tmp/err" >/dev/null
expect_eq "$?" "1" "unknown --part exits 1"
grep -q "Nope" "$tmp/err" || fail "the unknown part is named: $(cat "$tmp/err")"
"$articula" character fit "$heads/ict-facekit/generic_neutral_mesh.obj" --part M_Face=hair -o "$tmp/x.json" 2>"$tmp/err" >/dev/null
expect_eq "$?" "1" "unknown role exits 1"

echo '{"nose_tip": [0, "up"]}' > "$tmp/bad.json"
"$articula" character fit "$heads/ict-facekit/generic_neutral_mesh.obj" --landmarks "$tmp/bad.json" -o "$tmp/x.json" 2>"$tmp/err" >/dev/null
expect_eq "$?" "1" "bad landmarks exit 1"
grep -q "bad.json: /nose_tip" "$tmp/err" || fail "bad landmarks located: $(cat "$tmp/err")"

# No face: a cube has skin but no face.
printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nf 1 2 3 4\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n' > "$tmp/cube.obj"
"$articula" character fit "$tmp/cube.obj" -o "$tmp/x.json" 2>"$tmp/err" >/dev/null
expect_eq "$?" "1" "no face exits 1"
grep -q "no face found" "$tmp/err" || fail "no face says so: $(cat "$tmp/err")"
[ -e "$tmp/x.json" ] && fail "nothing written on failure"

# Hostile meshes through Assimp: each exits 1 naming the file, nothing is written.
printf 'v 0 0 0\nv 1 0 0\nf 1 2 9\n' > "$tmp/index.obj"
printf 'v 0 0 0\nv 1 0 0\n' > "$tmp/notriangles.obj"
head -c 3000 "$heads/ict-facekit/generic_neutral_mesh.obj" > "$tmp/truncated.obj"
printf 'garbage\001\002' > "$tmp/junk.obj"
echo "<COLLADA>" > "$tmp/bad.dae"
printf 'Kaydara FBX \001\377 not really' > "$tmp/bad.fbx"
for bad in index.obj notriangles.obj truncated.obj junk.obj bad.dae bad.fbx missing.obj mesh.stl; do
    "$articula" character fit "$tmp/$bad" -o "$tmp/h.json" 2>"$tmp/err" >/dev/null
    expect_eq "$?" "1" "$bad exits 1"
    grep -q "$tmp/$bad" "$tmp/err" || fail "$bad: the message names the file: $(cat "$tmp/err")"
    [ -e "$tmp/h.json" ] && fail "$bad: nothing written"
done

# A character file whose mesh changed is refused where it is used.
echo "# changed" >> "$tmp/moved/head.obj"
"$articula" character pose "$tmp/moved/head.char.json" -o "$tmp/x.obj" 2>"$tmp/err" >/dev/null
expect_eq "$?" "1" "changed mesh exits 1"
grep -q "changed since the fit" "$tmp/err" || fail "changed mesh says so: $(cat "$tmp/err")"
finish
