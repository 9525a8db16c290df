#!/usr/bin/env bash
# During playback the viewport redraws only where the face moved (Editor::viewportDamage):
# what the window shows after playing and pausing must be what a whole redraw of the same
# instant shows. Plays a phrase in the real window, pauses mid-way, takes a screenshot, makes
# the viewport redraw whole (the control net on, then off again), takes another, and compares
# the viewport's pixels.
set -euo pipefail
source "$(dirname "$0")/common.bash" "$@"
cp "$src/poses/ru.json" "$work/lib.json"

drive <<'EOF2'
import os
from ui_driver import Editor, fail, pixel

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
ed.key("space")
m = ed.wait(lambda m: not m["state"]["playing"], "the pause")
at = m["state"]["playhead"]
ed.fresh()
before = ed.screenshot(shot)

ed.click("Viewport/Net")
ed.wait(lambda m: m["widgets"]["Viewport/Net"]["value"] is True, "the net shown")
ed.click("Viewport/Net")
ed.wait(lambda m: m["widgets"]["Viewport/Net"]["value"] is False, "the net hidden again")
m = ed.fresh()
if m["state"]["playhead"] != at:
    fail("the playhead moved: %r -> %r" % (at, m["state"]["playhead"]))
after = ed.screenshot(shot)

x, y, w, h = m["widgets"]["Viewport/viewport"]["rect"]
off = far = skin = 0
for yy in range(y, y + h):
    for xx in range(x, x + w):
        a, b = pixel(before, xx, yy), pixel(after, xx, yy)
        d = max(abs(a[c] - b[c]) for c in range(3))
        off += d > 2
        far += d > 24
        skin += a[0] > 150 and a[0] > a[2] + 40
print("paused at %.3f s of %.3f s: %d of %d viewport pixels differ, %d by more than 24 levels; "
      "%d skin pixels" % (at, duration, off, w * h, far, skin))
if skin < 0.05 * w * h:
    fail("the viewport shows no face")
if far > 0.0005 * w * h:
    fail("the playing viewport left %d pixels that a whole redraw draws differently" % far)
ed.key("ctrl+q")
ed.wait_exit()
EOF2
