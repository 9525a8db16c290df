# Sourced by tests/gui/*.sh (not a test itself: CTest runs *.sh), with their arguments: the
# editor, the CLI, the source tree. Makes a scratch directory $work (removed on exit) holding
# the editor's state and config directories, and `drive`, which runs a Python script from
# stdin under Xvfb with ui_driver importable and WORK, EDITOR_BIN, CLI_BIN, SRC exported.
editor=$1 cli=$2 src=$3
work=$(mktemp -d)
xvfb_pid=
trap 'if [ -n "$xvfb_pid" ]; then kill "$xvfb_pid" 2>/dev/null || true; fi; rm -rf "$work"' EXIT
mkdir -p "$work/state" "$work/config"
export WORK=$work EDITOR_BIN=$editor CLI_BIN=$cli SRC=$src
export PYTHONPATH="$src/tests/gui${PYTHONPATH:+:$PYTHONPATH}"
# Xvfb picks a free display itself (-displayfd) and says which when it is ready, so GUI tests
# can run side by side (xvfb-run -a races: two servers starting at once take the same number).
drive() {
  Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp 3>"$work/display" 2>"$work/xvfb.log" &
  xvfb_pid=$!
  local waited=0
  until [ -s "$work/display" ]; do
    if ! kill -0 "$xvfb_pid" 2>/dev/null || [ $waited -ge 400 ]; then
      echo "FAIL: Xvfb did not start:" >&2; cat "$work/xvfb.log" >&2; return 1
    fi
    sleep 0.05; waited=$((waited + 1))
  done
  local rc=0
  DISPLAY=:$(head -n1 "$work/display") python3 - || rc=$?
  kill "$xvfb_pid" 2>/dev/null || true
  wait "$xvfb_pid" 2>/dev/null || true
  xvfb_pid=
  return $rc
}
