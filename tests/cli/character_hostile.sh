#!/usr/bin/env bash
# Hostile glTF files given to `articula character fit` (the character's glTF reader,
# character/gltf_document.hpp): each is refused with exit 1 and a message naming the file and
# the place (a JSON pointer, or the GLB byte), never a crash, a hang or a guess; a header
# claiming 100M vertices is refused before anything is allocated (under a 1 GB memory cap).
# Hostile OBJ files too (NaN, indices out of range, no triangles, huge numbers), at their line,
# and FBX files whose connections form a cycle.
# Usage: bash character_hostile.sh <path-to-articula> <source-dir>
source "$(dirname "$0")/common.bash" "$@"
need python3
cap=1000000  # KiB
grep -q __asan_init "$articula" && cap=unlimited

# A quad (two triangles) as GLB, spoiled in one place per file.
python3 - "$tmp" <<'PY'
import json, struct, sys
out = sys.argv[1]
pos = struct.pack("<12f", 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0)
idx = struct.pack("<6H", 0, 1, 2, 0, 2, 3)
def quad():
    return {"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
            "meshes": [{"name": "Face", "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2}]}],
            "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                           "min": [0, 0, 0], "max": [1, 1, 0]},
                          {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
                          {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"}],
            "bufferViews": [{"buffer": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 12}],
            "buffers": [{"byteLength": 60}]}
def glb(doc, bin_=pos + idx):
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    bin_ += b"\0" * (-len(bin_) % 4)
    return (struct.pack("<4sII", b"glTF", 2, 28 + len(text) + len(bin_)) + struct.pack("<II", len(text), 0x4E4F534A)
            + text + struct.pack("<II", len(bin_), 0x004E4942) + bin_)
def write(name, data):
    open(f"{out}/{name}", "wb").write(data)
write("truncated.glb", glb(quad())[:-20])
d = quad(); d["accessors"][1]["count"] = 3; write("wrong_count.glb", glb(d))
write("index_out_of_range.glb", glb(quad(), pos + struct.pack("<6H", 0, 1, 9, 0, 2, 3)))
write("nan_position.glb", glb(quad(), struct.pack("<12f", 0, 0, 0, float("nan"), 0, 0, 1, 1, 0, 0, 1, 0) + idx))
d = quad(); d["meshes"][0]["primitives"][0]["mode"] = 1; write("no_triangles.glb", glb(d))
d = quad(); d["accessors"][0]["count"] = 100_000_000; d["accessors"][1]["count"] = 100_000_000
write("hundred_million_vertices.glb", glb(d))
d = quad(); d["extensionsUsed"] = d["extensionsRequired"] = ["ACME_teleport"]; write("unknown_required.glb", glb(d))
PY

check() {  # FILE PLACE WHAT
    local file=$tmp/$1
    (ulimit -v "$cap"; "$articula" character fit "$file" -o "$tmp/c.json") >"$tmp/out" 2>"$tmp/err"
    local rc=$?
    [ "$rc" = 1 ] || fail "$1: exit $rc, expected 1 ($(head -c 300 "$tmp/err"))"
    grep -qF -- "$file: $2" "$tmp/err" || fail "$1: the message does not name '$file: $2': $(head -c 300 "$tmp/err")"
    grep -qF -- "$3" "$tmp/err" || fail "$1: the message does not say '$3': $(head -c 300 "$tmp/err")"
    [ -e "$tmp/c.json" ] && fail "$1: a character file was written"
}
check truncated.glb "byte 8" "truncated GLB"
check wrong_count.glb "/meshes/0/primitives/0/attributes/NORMAL" "POSITION has 4"
check index_out_of_range.glb "/accessors/2" "index 9"
check nan_position.glb "/accessors/0" "not a finite number"
check no_triangles.glb "/meshes" "no triangles"
check hundred_million_vertices.glb "/accessors/0/count" "exceeds the limit"
check unknown_required.glb "/extensionsRequired/0" "ACME_teleport"
check_at() {  # FILE LINE:COLUMN WHAT: a text file's place
    local file=$tmp/$1
    "$articula" character fit "$file" -o "$tmp/c.json" >"$tmp/out" 2>"$tmp/err"
    local rc=$?
    [ "$rc" = 1 ] || fail "$1: exit $rc, expected 1 ($(head -c 300 "$tmp/err"))"
    grep -qF -- "$file:$2: $3" "$tmp/err" || fail "$1: the message does not say '$file:$2: $3': $(head -c 300 "$tmp/err")"
    [ -e "$tmp/c.json" ] && fail "$1: a character file was written"
}

# Hostile OBJ files (read through Assimp, checked line by line first: assimp_mesh.cpp): each
# refused at its line and column.
tri='v 0 0 0\nv 1 0 0\nv 0 1 0\n'
printf "${tri}v nan 0 0\nf 1 2 3\n" > "$tmp/nan.obj"
printf 'v 1e39 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > "$tmp/overflow.obj"
printf "${tri}f 1 2 9\n" > "$tmp/index.obj"
printf "${tri}f 1 2 -4\n" > "$tmp/relative_index.obj"
printf "${tri}f 1 2 0\n" > "$tmp/zero_index.obj"
printf "${tri}f 1 2 4000000000\n" > "$tmp/huge_index.obj"
printf "${tri}f 1/1 2/2 99999999999999999999999/3\n" > "$tmp/huge_number.obj"
printf "${tri}l 1 2\nf 1 2\n" > "$tmp/no_faces.obj"
printf "${tri}f 1 2 x\n" > "$tmp/not_a_number.obj"
check_at nan.obj "4:3" "vertex 4 is not a finite position"
check_at overflow.obj "1:3" "vertex 1 is not a finite position"
check_at index.obj "4:7" "a face names vertex 9 of 3"
check_at relative_index.obj "4:7" "a face names vertex -4 of 3"
check_at zero_index.obj "4:7" "a face names vertex 0 of 3"
check_at huge_index.obj "4:7" "a face names vertex 4000000000 of 3"
check_at huge_number.obj "4:11" "a face names vertex"
check no_faces.obj "no triangles" "no face (f line) of three or more vertices"
check_at not_a_number.obj "4:7" "a face's vertex is not a number"

# FBX whose object connections form a cycle (Assimp 5.2.5 recursed into it until the stack
# overflowed: found by fuzz/fuzz_assimp.cpp), ASCII and binary: refused before Assimp reads it.
printf '; FBX 7.4.0 project file\nObjects:  {\n\tModel: 2, "Model::Face", "Mesh" {\n\t}\n}\nConnections:  {\n\tC: "OO",2,2\n}\n' \
    > "$tmp/cycle_ascii.fbx"
python3 - "$tmp/cycle_binary.fbx" <<'PY'
import struct, sys
def rec(start, name, props, kids=()):
    p = b"".join(props)
    at = start + 13 + len(name) + len(p)
    k = b""
    for kid in kids:
        k += rec(at + len(k), *kid)
    if kids:
        k += b"\0" * 13
    return struct.pack("<IIIB", start + 13 + len(name) + len(p) + len(k), len(props), len(p), len(name)) + name + p + k
L = lambda v: b"L" + struct.pack("<q", v)
oo = b"S" + struct.pack("<I", 2) + b"OO"
doc = b"Kaydara FBX Binary  \x00\x1a\x00" + struct.pack("<I", 7400)
doc += rec(len(doc), b"Connections", [], [(b"C", [oo, L(a), L(b)]) for a, b in [(1, 2), (2, 3), (3, 1)]])
open(sys.argv[1], "wb").write(doc + b"\0" * 13)
PY
check cycle_ascii.fbx "Connections: object 2" "a cycle of connections"
check cycle_binary.fbx "Connections: object 1" "a cycle of connections"
finish
