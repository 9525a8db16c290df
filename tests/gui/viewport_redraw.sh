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
import os, subprocess
from ui_driver import Editor, fail, pixel, read_png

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
# What the screen shows (the X server's copy, which only the damaged rectangles reach) must be
# the window's image too: ffmpeg grabs the screen (without the pointer).
grab = os.path.join(work, "screen.png")
subprocess.run(["ffmpeg", "-loglevel", "error", "-y", "-f", "x11grab", "-draw_mouse", "0",
                "-video_size", "%dx%d" % (before[0], before[1]), "-i", os.environ["DISPLAY"],
                "-frames:v", "1", grab], check=True)
screen = read_png(grab)

ed.click("Viewport/Net")
ed.wait(lambda m: m["widgets"]["Viewport/Net"]["value"] is True, "the net shown")
ed.click("Viewport/Net")
ed.wait(lambda m: m["widgets"]["Viewport/Net"]["value"] is False, "the net hidden again")
m = ed.fresh()
if m["state"]["playhead"] != at:
    fail("the playhead moved: %r -> %r" % (at, m["state"]["playhead"]))
after = ed.screenshot(shot)

x, y, w, h = m["widgets"]["Viewport/viewport"]["rect"]
def compare(a_img, b_img):
    off = far = skin = 0
    for yy in range(y, y + h):
        for xx in range(x, x + w):
            a, b = pixel(a_img, xx, yy), pixel(b_img, xx, yy)
            d = max(abs(a[c] - b[c]) for c in range(3))
            off += d > 2
            far += d > 24
            skin += a[0] > 150 and a[0] > a[2] + 40
    return off, far, skin
off, far, skin = compare(before, after)
print("paused at %.3f s of %.3f s: %d of %d viewport pixels differ, %d by more than 24 levels; "
      "%d skin pixels" % (at, duration, off, w * h, far, skin))
if skin < 0.05 * w * h:
    fail("the viewport shows no face")
if far > 0.0005 * w * h:
    fail("the playing viewport left %d pixels that a whole redraw draws differently" % far)
off, far, _ = compare(before, screen)
print("the screen's viewport after playing: %d pixels differ from the window's image" % off)
if off:
    fail("the screen shows %d viewport pixels other than the window's image" % off)
ed.key("ctrl+q")
ed.wait_exit()
EOF2
