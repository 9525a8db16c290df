# The preamble of the CLI tests: source "$(dirname "$0")/common.bash" "$@"
# $1 is the articula binary under test, $2 the source tree (tests/CMakeLists.txt passes both).
# Sets $articula and $src (absolute paths), a scratch directory $tmp (mode 0755, so that a
# test may enter it as user nobody; removed on exit), a failure count with fail and expect_eq,
# and finish, which ends the test with its verdict. The CLI is headless: DISPLAY is unset.
set -uo pipefail
test_name=$(basename "$0" .sh)
articula=${1:?usage: $0 ARTICULA_BINARY SOURCE_DIR}
case $articula in */*) articula=$(cd "$(dirname "$articula")" && pwd)/$(basename "$articula") ;; esac
src=$(cd "${2:?usage: $0 ARTICULA_BINARY SOURCE_DIR}" && pwd)
tmp=$(mktemp -d)
chmod 0755 "$tmp"
trap 'rm -rf "$tmp"' EXIT
export -n DISPLAY
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
expect_eq() { [ "$1" = "$2" ] || fail "$3: expected '$2', got '$1'"; }  # ACTUAL EXPECTED WHAT
# Exits 1 unless every named command is installed (./test installs them).
need() {
    local tool
    for tool; do
        command -v "$tool" >/dev/null || { echo "$test_name needs $tool (./test installs it)"; exit 1; }
    done
}
finish() {
    if [ "$failures" = 0 ]; then
        echo "$test_name: all passed"
        exit 0
    fi
    echo "$test_name: $failures failure(s)"
    exit 1
}
# Points a character file at MESH (its absolute path and sha256), written to OUT: for a mesh
# with the same meshes, primitives and vertices as the one fitted (a copy, a VRM made from it).
repoint_character() {  # CHAR.json MESH OUT.json
    python3 - "$@" <<'PY'
import hashlib, json, os, sys
src, mesh, out = sys.argv[1:]
c = json.load(open(src, encoding="utf-8"))
c["mesh"] = {"path": os.path.abspath(mesh), "sha256": hashlib.sha256(open(mesh, "rb").read()).hexdigest()}
json.dump(c, open(out, "w", encoding="utf-8"), ensure_ascii=False)
PY
}
# The character file of a test head (NAME: valid or ict) fitted once for all the character
# tests by cli.character_fit (the CTest fixture character_fits leaves it in
# $ARTICULA_CHARACTER_FITS): the fit is their slow part, ten times that under the sanitizers.
# Run alone, without the fixture, the head is fitted here.
character_of() {  # NAME MESH OUT.json
    local shared=${ARTICULA_CHARACTER_FITS:-}/$1.json
    if [ -n "${ARTICULA_CHARACTER_FITS:-}" ] && [ -f "$shared" ]; then
        repoint_character "$shared" "$2" "$3"
    else
        "$articula" character fit "$2" -o "$3" >"$tmp/fit-$1.out" 2>&1 || { cat "$tmp/fit-$1.out"; return 1; }
    fi
}
