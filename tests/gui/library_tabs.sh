#!/usr/bin/env bash
# The Library's tab labels are whole at the default window size (issue 20): with a character
# open the tab bar holds seven tabs (Poses, Muscles, Net, Info, Parts, Landmarks, Fit), which
# ImGui would shorten to "Pa…", "La…" in the default 290-pixel Library; the Library widens to
# its tabs instead. Each library tab keeps the width it has without a character, and the
# character's tabs are as wide as labels of their length are.
set -euo pipefail
source "$(dirname "$0")/common.bash" "$@"
cp "$src/tests/data/heads/ict-facekit/generic_neutral_mesh.obj" "$work/head.obj"
"$CLI_BIN" character fit "$work/head.obj" -o "$work/head.char.json" >"$work/fit.txt"

drive <<'PY'
import os
from ui_driver import Editor, fail

work = os.environ["WORK"]
shot = os.path.join(work, "shot.png")

def tab_widths(m):
    return {k.split("/")[1]: w["rect"][2] for k, w in m["widgets"].items()
            if w.get("kind") == "tab" and k.startswith("Library/")}

ed = Editor(os.environ["EDITOR_BIN"], [], work)
m = ed.wait(lambda m: "Library/Poses" in m["widgets"], "the library's tabs")
plain = tab_widths(m)
ed.kill()
print("without a character:", plain)

ed = Editor(os.environ["EDITOR_BIN"], [os.path.join(work, "head.char.json"), "--screenshot", shot],
            work)
m = ed.wait(lambda m: m["state"]["character"] is not None and "Library/Fit" in m["widgets"],
            "the character's tabs")
m = ed.fresh()
ed.screenshot(shot, keep_as=os.path.join(work, "tabs.png"))
tabs = tab_widths(m)
print("with a character:", tabs)
if sorted(tabs) != sorted(["Poses", "Muscles", "Net", "Info", "Parts", "Landmarks", "Fit"]):
    fail("the Library's tabs are not the seven expected: %s" % sorted(tabs))
for name, w in plain.items():
    if abs(tabs[name] - w) > 1:
        fail("the %s tab is %d pixels wide with a character open, %d without: its label is "
             "shortened" % (name, tabs[name], w))
# A label's width grows with its letters: Landmarks (9) is wider than Muscles (7), Parts (5)
# about as wide as Poses (5), Fit (3) as Net (3).
if tabs["Landmarks"] <= tabs["Muscles"]:
    fail("the Landmarks tab (%d px) is not wider than Muscles (%d px): its label is shortened"
         % (tabs["Landmarks"], tabs["Muscles"]))
for a, b in (("Parts", "Poses"), ("Fit", "Net")):
    if abs(tabs[a] - tabs[b]) > 0.25 * tabs[b]:
        fail("the %s tab (%d px) is not about as wide as %s (%d px)" % (a, tabs[a], b, tabs[b]))
# All of the tab bar inside the Library window.
right = max(w["rect"][0] + w["rect"][2] for k, w in m["widgets"].items()
            if w.get("kind") == "tab" and k.startswith("Library/"))
viewport = ed.widget("Viewport/viewport")["rect"]
if right > viewport[0]:
    fail("the tab bar (to x %d) runs under the viewport (from x %d)" % (right, viewport[0]))
ed.kill()
PY
