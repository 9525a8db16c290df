#!/usr/bin/env bash
# During playback the viewport redraws only where the face moved (Editor::viewportDamage):
# what the window shows after playing and pausing must be what a whole redraw of the same
# instant shows. Plays a phrase in the real window, pauses mid-way, takes a screenshot, makes
# the viewport redraw whole (the control net on, then off again), takes another, and compares
# the viewport's pixels; then the screen itself (ffmpeg's x11grab) against the window's image.
set -euo pipefail
source "$(dirname "$0")/common.bash" "$@"
cp "$src/poses/ru.json" "$work/lib.json"

drive <<'EOF2'
import os
from ui_driver import Editor, check_paused_redraw, fail

work = os.environ["WORK"]
lib = os.path.join(work, "lib.json")
shot = os.path.join(work, "shot.png")
ed = Editor(os.environ["EDITOR_BIN"], [lib, "--screenshot", shot], work)
ed.wait(lambda m: m["state"]["path"] == lib, "the library")
ed.type_into("Timeline/Text", "Мама мыла раму", lambda m: m["state"]["text"])
ed.key("Return")
m = ed.wait(lambda m: m["state"]["spoken_text"] == "Мама мыла раму", "the timeline")
duration = m["state"]["duration"]
ed.wait(lambda m: not m["state"]["playing"], "Speak's playback to end")

ed.move(*ed.centre("Viewport/viewport"))
ed.key("Home", "space")
ed.wait(lambda m: m["state"]["playing"] and m["state"]["playhead"] > 0.45 * duration,
        "the playhead past the middle")
check_paused_redraw(ed, shot, work, duration)
ed.key("ctrl+q")
ed.wait_exit()
EOF2
