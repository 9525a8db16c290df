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
