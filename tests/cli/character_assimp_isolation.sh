#!/usr/bin/env bash
# OBJ / FBX / DAE are read by Assimp in a child process (character/assimp_mesh.hpp): a file
# that crashes Debian's Assimp 5.2.5 is an error naming the file (exit 1), not a crash of
# articula (139); a reader that fails, dies or sends garbage is one too; a good OBJ fits
# exactly as it did when Assimp ran in-process.
source "$(dirname "$0")/common.bash" "$@"
heads="$src/tests/data/heads"

# The COLLADA file on which Assimp 5.2.5 dereferences a null pointer (found by
# fuzz/fuzz_assimp.cpp; its corpus input starts with the byte that picks the format).
tail -c +2 "$src/fuzz/corpus/fuzz_assimp/dae_segv_97ee733e" > "$tmp/crash.dae"
"$articula" character fit "$tmp/crash.dae" -o "$tmp/c.json" >"$tmp/out" 2>"$tmp/err"
expect_eq "$?" "1" "a file that crashes Assimp exits 1"
grep -qF "$tmp/crash.dae: Assimp crashed reading it (signal 11, SIGSEGV)" "$tmp/err" ||
    fail "the crash is said, naming the file: $(cat "$tmp/err")"
[ -e "$tmp/c.json" ] && fail "nothing written after the crash"
[ -s "$tmp/out" ] && fail "nothing on stdout after the crash: $(cat "$tmp/out")"

# A good OBJ: the parts, the fit figures and what is bound are those of the in-process reader
# (recorded before the isolation; the character file was byte-identical).
cp "$heads/ict-facekit/generic_neutral_mesh.obj" "$tmp/head.obj"
if "$articula" character fit "$tmp/head.obj" -o "$tmp/head.char.json" >"$tmp/fit.txt" 2>"$tmp/err"; then
    cat >"$tmp/expected.txt" <<'EOF'
  mesh 0.0 defaultobject            M_Face                   skin         9409 vertices
  mesh 1.0 M_BackHead               M_BackHead               skin         5015 vertices
  mesh 2.0 M_GumsTongue             M_GumsTongue             lower_teeth  2977 vertices
  mesh 3.0 M_Teeth                  M_Teeth                  lower_teeth  4412 vertices
  mesh 4.0 M_ScleraLeft             M_ScleraLeft             eyes         770 vertices
  mesh 5.0 M_IrisLeft               M_IrisLeft               eyes         800 vertices
  mesh 6.0 M_ScleraRight            M_ScleraRight            eyes         770 vertices
  mesh 7.0 M_IrisRight              M_IrisRight              eyes         800 vertices
  mesh 8.0 M_LacrimalFluid          M_LacrimalFluid          other        408 vertices
  mesh 9.0 M_EyeBlend               M_EyeBlend               other        48 vertices
  mesh 10.0 M_EyeOcclusion           M_EyeOcclusion           other        304 vertices
  mesh 11.0 M_EyeLashes              M_EyeLashes              other        1222 vertices
fit: mean 0.448 %, p95 1.259 %, max 3.619 % of the head height (20.61), over 5941 face vertices; goal mean <= 0.5 %, p95 <= 1.5 %: met
bound: 11872 vertices move (the face's skin, the mouth interior, the lower jaw)
EOF
    grep -E '^  mesh |^fit: |^bound: ' "$tmp/fit.txt" >"$tmp/got.txt"
    diff "$tmp/expected.txt" "$tmp/got.txt" >"$tmp/diff" || fail "the OBJ fits as before: $(cat "$tmp/diff")"
else
    fail "the OBJ fits: $(cat "$tmp/err")"
fi

# The reader's own failures, through ARTICULA_ASSIMP_READER (a stand-in program): each is an
# error naming the file, exit 1, nothing written.
fake() {  # NAME BODY: a reader script
    printf '#!/bin/sh\n%s\n' "$2" >"$tmp/$1"
    chmod +x "$tmp/$1"
}
fake segv 'kill -SEGV $$'
fake exit3 'exit 3'
fake garbage 'echo not a reply'
fake truncated 'printf "ARTASSIM\001\000\000\000\000\000\000\000\377\000\000\000\000\000\000\000"'
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$tmp/tri.obj"
for entry in "segv:Assimp crashed reading it (signal 11, SIGSEGV)" \
    "exit3:the Assimp reader failed (exit 3)" \
    "garbage:the Assimp reader's reply is malformed at byte 0: 12 bytes, shorter than its 24-byte header" \
    "truncated:the Assimp reader's reply is malformed at byte 16: the header says 255 bytes follow, 0 do" \
    "missing:cannot read it: cannot run the Assimp reader $tmp/missing: No such file or directory"; do
    reader=${entry%%:*} said=${entry#*:}
    ARTICULA_ASSIMP_READER=$tmp/$reader "$articula" character fit "$tmp/tri.obj" -o "$tmp/r.json" \
        >/dev/null 2>"$tmp/err"
    expect_eq "$?" "1" "reader $reader: exit 1"
    grep -qF "$tmp/tri.obj: $said" "$tmp/err" || fail "reader $reader: '$said': $(cat "$tmp/err")"
    [ -e "$tmp/r.json" ] && fail "reader $reader: nothing written"
done

# Where the reader is found when ARTICULA_ASSIMP_READER is not set: beside the program (an
# installed bin/), then ../libexec/articula/, before the build tree's baked-in one. A stand-in
# that exits 3 shows which ran.
mkdir -p "$tmp/prefix/bin" "$tmp/prefix/libexec/articula"
cp "$articula" "$tmp/prefix/bin/articula"
fake prefix/libexec/articula/articula-assimp-reader 'exit 3'
"$tmp/prefix/bin/articula" character fit "$tmp/tri.obj" -o "$tmp/r.json" >/dev/null 2>"$tmp/err"
grep -qF "$tmp/tri.obj: the Assimp reader failed (exit 3)" "$tmp/err" ||
    fail "the reader in ../libexec/articula/ is used: $(cat "$tmp/err")"
fake prefix/bin/articula-assimp-reader 'exit 4'
"$tmp/prefix/bin/articula" character fit "$tmp/tri.obj" -o "$tmp/r.json" >/dev/null 2>"$tmp/err"
grep -qF "$tmp/tri.obj: the Assimp reader failed (exit 4)" "$tmp/err" ||
    fail "the reader beside the program comes first: $(cat "$tmp/err")"
finish
