# Sourced by tests/gui/*.sh (not a test itself: CTest runs *.sh), with their arguments: the
# editor, the CLI, the source tree. Makes a scratch directory $work (removed on exit) holding
# the editor's state and config directories, and `drive`, which runs a Python script from
# stdin under Xvfb with ui_driver importable and WORK, EDITOR_BIN, CLI_BIN, SRC exported.
editor=$1 cli=$2 src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/state" "$work/config"
export WORK=$work EDITOR_BIN=$editor CLI_BIN=$cli SRC=$src
export PYTHONPATH="$src/tests/gui${PYTHONPATH:+:$PYTHONPATH}"
drive() { xvfb-run -a -s "-screen 0 1280x800x24" python3 -; }
