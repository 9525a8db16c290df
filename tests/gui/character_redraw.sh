#!/usr/bin/env bash
# With a character open (the ICT FaceKit head), playback redraws only the box around the
# mesh's moved triangles (present/mesh_damage, Editor::viewportDamage), as the built-in head
# does (viewport_redraw.sh): what the window shows after playing and pausing must be what a
# whole redraw of the same instant shows, and an idle frame draws no viewport at all.
set -euo pipefail
source "$(dirname "$0")/common.bash" "$@"
cp "$src/tests/data/heads/ict-facekit/generic_neutral_mesh.obj" "$work/head.obj"
"$CLI_BIN" character fit "$work/head.obj" --library "$src/poses/ru.json" \
    -o "$work/lib.json" >"$work/fit.txt"

drive <<'EOF2'
import os
from ui_driver import Editor, check_paused_redraw, fail

work = os.environ["WORK"]
lib = os.path.join(work, "lib.json")
shot = os.path.join(work, "shot.png")
ed = Editor(os.environ["EDITOR_BIN"], [lib, "--screenshot", shot], work)
ed.wait(lambda m: m["state"]["path"] == lib and m["state"]["character"] is not None,
        "the character")
ed.wait(lambda m: m["state"]["character"]["visemes"] == 15, "the viseme strip", timeout=90)
ed.type_into("Timeline/Text", "Мама мыла раму", lambda m: m["state"]["text"])
ed.key("Return")
m = ed.wait(lambda m: m["state"]["spoken_text"] == "Мама мыла раму", "the timeline")
duration = m["state"]["duration"]
ed.wait(lambda m: not m["state"]["playing"], "Speak's playback to end")

ed.move(*ed.centre("Viewport/viewport"))
ed.key("Home", "space")
shares = []
def past_middle(m):
    if m["state"]["playing"] and m["state"]["playhead"] > 0.05 * duration:
        shares.append(m["state"]["view_damage"])
    return m["state"]["playing"] and m["state"]["playhead"] > 0.45 * duration
ed.wait(past_middle, "the playhead past the middle")
print("playing: the share of the canvas drawn again, per frame seen: %s" %
      " ".join("%.2f" % s for s in shares))
if not shares or min(shares) > 0.9:
    fail("playback on the character redraws the whole canvas every frame")
check_paused_redraw(ed, shot, work, duration)
# Idle frames (input over the library, the face still) draw no viewport.
m = ed.fresh()
draws, frame = m["state"]["view_draws"], m["frame"]
lx, ly, lw, lh = ed.widget("Library/Poses")["rect"]
for i in range(8):
    ed.move(lx + 10 + 20 * (i % 2), ly + 200 + 4 * i)
m = ed.wait(lambda m: m["frame"] > frame + 8, "idle frames")
if m["state"]["view_draws"] != draws:
    fail("%d idle frames drew the viewport %d times" % (m["frame"] - frame,
                                                        m["state"]["view_draws"] - draws))
ed.key("ctrl+q")
ed.wait_exit()
EOF2
