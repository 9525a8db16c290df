#!/usr/bin/env bash
# Real consumers of `articula export --character` (issue 19), on the two heads nobody here
# made (tests/data/heads): the VALID avatar (GLB: meshopt + quantization + webp, rigged) and
# the ICT FaceKit head (OBJ in, new glTF out), and a VRM 1.0 made from the VALID avatar by
# tests/cli/make_vrm.py (no real VRM is at hand):
# - the Khronos glTF-Validator: 0 errors, and no warning the input does not already have;
# - three.js's GLTFLoader with its meshopt decoder, in node: every target name on the right
#   mesh, with the input's vertex count; for the VRM, @pixiv/three-vrm: aa = 1 sets viseme_aa
#   and opens the mouth;
# - Blender (one run for all files): the shape keys on a mesh with the input's vertex count.
#   Debian 12's Blender 3.4 refuses a file that requires EXT_texture_webp, so it reads a copy
#   without that requirement (tests/cli/gltf_unrequire.py; the textures are then not shown).
# Needs node, the validator (tools/gltf-validator), three.js (tools/three) and blender, which
# ./test installs; without them the test is skipped (exit 77).
source "$(dirname "$0")/common.bash" "$@"
validator=${ARTICULA_GLTF_VALIDATOR:-$src/tools/gltf-validator/node_modules/gltf-validator}
three=$src/tools/three
blender=${ARTICULA_BLENDER:-blender}
for tool in node python3 "$blender"; do
    command -v "$tool" >/dev/null || { echo "SKIP: $tool is not installed (./test installs it)"; exit 77; }
done
[ -f "$validator/package.json" ] || { echo "SKIP: no glTF-Validator in $validator"; exit 77; }
[ -d "$three/node_modules/three" ] && [ -d "$three/node_modules/@pixiv/three-vrm" ] ||
    { echo "SKIP: no three.js in $three (npm ci --prefix $three)"; exit 77; }
valid=$src/tests/data/heads/valid-avatar/White_M_1_Casual.glb
ict=$src/tests/data/heads/ict-facekit/generic_neutral_mesh.obj
oculus="viseme_sil viseme_PP viseme_FF viseme_TH viseme_DD viseme_kk viseme_CH viseme_SS viseme_nn viseme_RR viseme_aa viseme_E viseme_I viseme_O viseme_U"
vrchat="vrc.v_sil vrc.v_pp vrc.v_ff vrc.v_th vrc.v_dd vrc.v_kk vrc.v_ch vrc.v_ss vrc.v_nn vrc.v_rr vrc.v_aa vrc.v_e vrc.v_ih vrc.v_oh vrc.v_ou"
arkit="jawOpen mouthClose mouthFunnel mouthPucker mouthSmile_L mouthSmile_R mouthLowerDown_L mouthLowerDown_R mouthUpperUp_L mouthUpperUp_R mouthPress_L mouthPress_R mouthRollLower mouthRollUpper"

run() {  # WHAT COMMAND...: runs it, failing the test with its messages when it fails
    local what=$1
    shift
    "$@" >"$tmp/out" 2>&1 || { cat "$tmp/out"; fail "$what"; return 1; }
}
# The fit is the slow part (seconds, ten times that under the sanitizers): each head is fitted
# once for all the character tests (character_of, common.bash), and the VRM made from VALID, a
# copy of it and its export, with the same meshes, primitives and vertices, get its character
# file with the mesh's path and sha256 changed.
same_fit() { repoint_character "$@"; }  # CHAR.json MESH OUT.json
python3 "$src/tests/cli/make_vrm.py" "$valid" "$tmp/valid.vrm" || fail "make_vrm.py"
character_of valid "$valid" "$tmp/valid.json" || fail "fit VALID"
same_fit "$tmp/valid.json" "$tmp/valid.vrm" "$tmp/vrm.json" || fail "the VRM's character file"
character_of ict "$ict" "$tmp/ict.json" || fail "fit ICT"
run "export VALID" "$articula" export "Мама мыла раму" --character "$tmp/valid.json" --visemes oculus \
    --visemes vrchat -o "$tmp/valid.glb"
grep -q "EXT_meshopt_compression was decoded and is written plain" "$tmp/out" ||
    fail "the export does not say the meshopt input is written plain"
# The VRM is written re-encoded (--compress meshopt): three.js's own meshopt decoder must read
# our encoding for aa to move the lips below.
run "export the VRM" "$articula" export --character "$tmp/vrm.json" --visemes oculus --compress meshopt \
    -o "$tmp/talking.vrm"
grep -q "re-encoded with EXT_meshopt_compression" "$tmp/out" || fail "the VRM export does not say it re-encoded"
grep -q "VRM expression aa -> viseme_aa" "$tmp/out" || fail "the VRM export does not bind aa"
run "export ICT" "$articula" export --character "$tmp/ict.json" --visemes oculus --visemes arkit-mouth \
    -o "$tmp/ict.glb"
# A cue file drives the animation too, named after the file (the vrchat targets move).
run "cues" "$articula" export "Мама мыла раму" --format rhubarb-tsv --mouth-set oculus -o "$tmp/mama.tsv"
run "export ICT with cues" "$articula" export --cues "$tmp/mama.tsv" --character "$tmp/ict.json" --visemes vrchat \
    -o "$tmp/ict_cues.gltf"
grep -q 'animation "mama": 17 STEP keys, 2.960 s, driving the vrchat targets' "$tmp/out" ||
    fail "the cue file's animation: $(cat "$tmp/out")"

# A target name already in the file is refused (before the deformer runs) unless --replace;
# the output keeps the input's family; --visemes needs --character.
same_fit "$tmp/valid.json" "$tmp/valid.glb" "$tmp/again.json" || fail "the export's character file"
"$articula" export --character "$tmp/again.json" --visemes oculus -o "$tmp/twice.glb" 2>"$tmp/err"
rc=$?
expect_eq "$rc" 1 "exporting viseme_* onto a file that has them"
grep -qF 'already has a morph target "viseme_sil" (mesh 0 "H_DDS_HighRes"): use --replace' "$tmp/err" ||
    fail "the clash message: $(cat "$tmp/err")"
[ -e "$tmp/twice.glb" ] && fail "a refused export wrote its output"
run "export --replace" "$articula" export --character "$tmp/again.json" --visemes oculus --replace -o "$tmp/twice.glb"
grep -q "(30 replaced)" "$tmp/out" || fail "--replace does not say it replaced 15 names on 2 meshes: $(cat "$tmp/out")"
"$articula" export --character "$tmp/valid.json" -o "$tmp/valid.vrm.out.vrm" 2>"$tmp/err"
expect_eq "$?" 1 "a .glb character written as .vrm"
grep -q "keeps the input's format family" "$tmp/err" || fail "the family message: $(cat "$tmp/err")"
"$articula" export "ма" --visemes oculus -o "$tmp/x.glb" 2>/dev/null
expect_eq "$?" 2 "--visemes without --character"
cp "$valid" "$tmp/mine.glb" && same_fit "$tmp/valid.json" "$tmp/mine.glb" "$tmp/mine.json"
"$articula" export --character "$tmp/mine.json" -o "$tmp/mine.glb" 2>/dev/null
expect_eq "$?" 2 "an export over the character's own mesh"
cmp -s "$valid" "$tmp/mine.glb" || fail "the character's own mesh was overwritten"

node "$src/tests/cli/character_validate.js" "$validator" "$tmp/valid.glb" "$valid" "$tmp/ict.glb" - "$tmp/ict_cues.gltf" - \
    "$tmp/talking.vrm" "$tmp/valid.vrm" || fail "the glTF-Validator (above)"

# shellcheck disable=SC2086
node "$src/tests/cli/character_three.mjs" "$three" "$tmp/valid.glb" H_DDS_HighRes 22102 $oculus $vrchat ||
    fail "three.js: the VALID skin"
# shellcheck disable=SC2086
node "$src/tests/cli/character_three.mjs" "$three" "$tmp/valid.glb" h_TeethDown 4737 $oculus $vrchat ||
    fail "three.js: the VALID lower teeth"
# shellcheck disable=SC2086
node "$src/tests/cli/character_three.mjs" "$three" "$tmp/ict.glb" defaultobject 9409 $oculus $arkit ||
    fail "three.js: the ICT face"
# shellcheck disable=SC2086
node "$src/tests/cli/character_three.mjs" "$three" "$tmp/talking.vrm" H_DDS_HighRes 22102 --vrm $oculus ||
    fail "three-vrm: the VRM"

# shellcheck disable=SC2086
node "$src/tests/cli/character_three.mjs" "$three" "$tmp/twice.glb" H_DDS_HighRes 22102 $oculus >"$tmp/out" ||
    fail "three.js: the replaced export"
grep -q "95 morph targets" "$tmp/out" || fail "--replace changed the target count: $(cat "$tmp/out")"

python3 "$src/tests/cli/gltf_unrequire.py" "$tmp/valid.glb" "$tmp/valid-blender.glb" EXT_texture_webp
HOME=$tmp "$blender" -b --factory-startup --python-exit-code 1 --python "$src/tests/cli/gltf_blender.py" -- \
    "$tmp/valid-blender.glb" "$tmp/ict.glb" >"$tmp/blender.log" 2>&1 || { tail -30 "$tmp/blender.log"; fail "blender"; }
grep '^ARTICULA ' "$tmp/blender.log" | sed 's/^ARTICULA //' >"$tmp/blender.jsonl"
python3 - "$tmp/blender.jsonl" "$oculus $vrchat" "$oculus $arkit" <<'PY' || fail "Blender's import (above)"
import json, sys
reports = [json.loads(line) for line in open(sys.argv[1], encoding="utf-8")]
want = {"valid-blender.glb": {"H_DDS_HighRes": 22102, "h_TeethDown": 4737}, "ict.glb": {"defaultobject": 9409}}
names = {"valid-blender.glb": sys.argv[2].split(), "ict.glb": sys.argv[3].split()}
bad = 0
if len(reports) != 2:
    print(f"Blender reported {len(reports)} of 2 files"); sys.exit(1)
for r in reports:
    file = r["file"].rsplit("/", 1)[-1]
    if r["import"] != ["FINISHED"]:
        print(f"{file}: import {r['import']}"); bad = 1
    for mesh, vertices in want[file].items():
        found = [m for m in r["meshes"] if m["name"].split(".")[0] == mesh]
        if not found:
            print(f"{file}: no mesh {mesh} in {[m['name'] for m in r['meshes']]}"); bad = 1; continue
        m = found[0]
        missing = [n for n in names[file] if n not in m["shape_keys"]]
        print(f"{file}: {m['name']}: {m['vertices']} vertices, {len(m['shape_keys'])} shape keys"
              + (f", MISSING {missing}" if missing else ", every target a shape key"))
        if m["vertices"] != vertices or missing or m["shape_keys"][:1] != ["Basis"]:
            bad = 1
sys.exit(bad)
PY
finish
