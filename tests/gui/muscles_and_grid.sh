#!/usr/bin/env bash
# Muscles and grid mode in the real editor window under Xvfb: add a muscle, place its centre
# by clicking the face and move it by dragging, mirror it, rename it, show its heat map;
# then in grid mode select a control point, drag it (its mirror partner follows), box-select,
# and check in the saved file that the rest net changed symmetrically. Undo takes it all back.
set -euo pipefail
source "$(dirname "$0")/common.bash" "$@"
cp "$src/tests/data/libraries/editor_face.json" "$work/lib.json"

drive <<'EOF'
import json, math, os, subprocess, sys
from ui_driver import Editor, fail, pixel

work = os.environ["WORK"]
lib_path = os.path.join(work, "lib.json")
with open(lib_path, encoding="utf-8") as f:
    before = json.load(f)
ed = Editor(os.environ["EDITOR_BIN"], [lib_path, "--screenshot", os.path.join(work, "shot.png")], work)
m = ed.wait(lambda m: m["state"]["path"].endswith("lib.json"), "the library")
n0 = len(m["state"]["muscle_names"])

# Add a muscle: it is selected and the Place tool is on.
ed.click("Library/Muscles")
ed.click("Library/Muscles/Add")
m = ed.wait(lambda m: len(m["state"]["muscle_names"]) == n0 + 1 and m["state"]["tool"] == "place muscle",
            "a new muscle and the place tool")
name = m["state"]["selected_muscle"]
start = m["state"]["selected_muscle_centre"]
print("added", name, "at", start)

# Click the face left of the mouth (the head's right side): the centre moves there.
ed.click("Viewport/viewport", fx=0.45, fy=0.62)
m = ed.wait(lambda m: m["state"]["selected_muscle_centre"] != start and m["state"]["undo"] != "",
            "the click to place the centre")
placed = m["state"]["selected_muscle_centre"]
print("placed at", placed, "undo:", m["state"]["undo"])
if not (placed[0] < 20 and 3 < placed[1] < 15):
    fail("the centre %s is not where the click was (left of the midline, mouth height)" % placed)

# Drag on the face: one move, one undo step.
ed.drag("Viewport/viewport", -30, 25, fx=0.45, fy=0.62)
m = ed.wait(lambda m: m["state"]["selected_muscle_centre"] != placed and m["state"]["undo"] != "",
            "the drag to move the centre")
moved = m["state"]["selected_muscle_centre"]
print("dragged to", moved)
if not (moved[0] < placed[0] and moved[1] < placed[1]):
    fail("dragging left and down should move the centre to a smaller column and row")

# Heat map on: the viewport shows the influence colours.
img0 = ed.screenshot(os.path.join(work, "shot.png"))
ed.click("Library/Muscles/Heat map")
ed.wait(lambda m: m["widgets"]["Library/Muscles/Heat map"]["value"], "the heat map toggle")
ed.fresh()
img1 = ed.screenshot(os.path.join(work, "shot.png"))
x, y, w, h = ed.widget("Viewport/viewport")["rect"]
changed = sum(1 for yy in range(y, y + h, 3) for xx in range(x, x + w, 3)
              if sum(abs(a - b) for a, b in zip(pixel(img0, xx, yy), pixel(img1, xx, yy))) > 60)
print("heat map changed %d sampled pixels" % changed)
if changed < 30:
    fail("the heat map does not show on the face")

# Mirror it, then rename the source: the twin follows the new name.
ed.click("Library/Muscles/Mirror")
m = ed.wait(lambda m: len(m["state"]["muscle_names"]) == n0 + 2, "the mirror twin")
twin = m["state"]["selected_muscle"]
tc = m["state"]["selected_muscle_centre"]
print("twin", twin, "at", tc)
if abs(tc[0] - (40 - moved[0])) > 1e-6 or abs(tc[1] - moved[1]) > 1e-6:
    fail("the twin's centre %s is not the mirror of %s" % (tc, moved))
ed.click("Library/Muscles/muscle list/" + name)
ed.wait(lambda m: m["state"]["selected_muscle"] == name, "selecting the source again")
ed.click("Library/Muscles/Rename…")
ed.wait(lambda m: m["state"]["modal"] == "Rename muscle", "the rename popup")
ed.type_into("Rename muscle/New name", "cheek_R",
             lambda m: m["widgets"]["Rename muscle/New name"]["value"])
ed.key("Return")
m = ed.wait(lambda m: "cheek_R" in m["state"]["muscle_names"], "the rename")
if name in m["state"]["muscle_names"]:
    fail("the old name is still there")

# Grid mode: pick the control point nearest the viewport centre's left, drag it up.
ed.click("Library/Net")
m = ed.wait(lambda m: m["state"]["tool"] == "grid" and any(
    k.startswith("Viewport/control point ") for k in m["widgets"]), "grid mode")
vx, vy, vw, vh = m["widgets"]["Viewport/viewport"]["rect"]
target = (vx + vw * 0.44, vy + vh * 0.45)
def dist(item):
    r = item[1]["rect"]
    return math.hypot(r[0] + r[2] / 2 - target[0], r[1] + r[3] / 2 - target[1])
key, point = min(((k, v) for k, v in m["widgets"].items() if k.startswith("Viewport/control point ")),
                 key=dist)
index = int(key.rsplit(" ", 1)[1])
ci, cj = point["value"]
print("control point", index, (ci, cj))
ed.click(key)
ed.wait(lambda m: m["state"]["selected_points"] == [index], "the point selected")
ed.drag(key, 0, -25)
m = ed.wait(lambda m: m["state"]["undo"] == "Move a control point", "the point drag")

# Save As and compare the rest net: the point moved, its partner mirrors it.
target_file = os.path.join(work, "grid.json")
ed.key("ctrl+shift+s")
ed.wait(lambda m: m["state"]["modal"] == "file dialog", "the Save As dialog")
ed.type_into("file dialog/##path", target_file, lambda m: m["widgets"]["file dialog/##path"]["value"])
ed.key("Return")
ed.wait(lambda m: m["state"]["path"] == target_file and not m["state"]["dirty"], "saving")
r = subprocess.run([os.environ["CLI_BIN"], "validate", target_file], capture_output=True, text=True)
if r.returncode != 0:
    fail("the saved library does not validate: " + r.stdout + r.stderr)
with open(target_file, encoding="utf-8") as f:
    after = json.load(f)
nu = after["head"]["nu"]
old_p, new_p = before["head"]["net"][cj][ci], after["head"]["net"][cj][ci]
mi = (nu - ci) % nu
old_m, new_m = before["head"]["net"][cj][mi], after["head"]["net"][cj][mi]
print("point", old_p, "->", new_p, "; partner", old_m, "->", new_m)
if new_p[1] <= old_p[1] + 1e-4:
    fail("dragging the point up did not raise its latitude")
if abs(new_m[0] + new_p[0]) > 1e-6 or abs(new_m[1] - new_p[1]) > 1e-6 or abs(new_m[2] - new_p[2]) > 1e-6:
    fail("the mirror partner does not mirror the point")
names = [mm["name"] for mm in after["muscles"]]
if "cheek_R" not in names or not any(mm.get("mirror_of") == "cheek_R" for mm in after["muscles"]):
    fail("the saved file lacks the muscle and its twin: %s" % names)

# Box-select from the viewport's empty corner over the face.
ed.drag("Viewport/viewport", int(vw * 0.35), int(vh * 0.35), fx=0.02, fy=0.03)
m = ed.wait(lambda m: len(m["state"]["selected_points"]) > 3, "the box selection")
print("box selected", len(m["state"]["selected_points"]), "points")

# From the front, a box over the whole viewport selects what the user sees: the forehead's
# midline point, not the back of the head, nor the mouth cavity's deepest row (10, between
# the corners), hidden behind the closed lips. (Rows 9 and 11 sit at the lips' contact line.)
ed.click("Viewport/Front")
ed.drag("Viewport/viewport", int(vw * 0.96), int(vh * 0.94), fx=0.02, fy=0.03)
mid = nu // 2
cavity = {i + nu * 10 for i in range(mid - 3, mid + 4)}
def whole_face(m):
    return mid + nu * 24 in m["state"]["selected_points"]
m = ed.wait(whole_face, "the whole-view box selection")
sel = set(m["state"]["selected_points"])
print("whole-view box selected", len(sel), "of", nu * after["head"]["nv"], "points")
if sel & cavity:
    fail("box-select picked hidden mouth-cavity points %s" % sorted(sel & cavity))
if nu * 15 in sel or len(sel) > nu * after["head"]["nv"] * 0.7:
    fail("box-select picked points on the back of the head")

# Undo everything back to the opened file: the document is clean again... relative to the
# save, so undoing past it leaves it dirty; redo one step and it is back.
ed.move(vx + 5, vy + 5)
steps = 0
while True:
    m = ed.fresh()
    if m["state"]["undo"] == "":
        break
    ed.key("ctrl+z")
    steps += 1
    if steps > 20:
        fail("too many undo steps")
print("undid %d steps" % steps)
if len(m["state"]["muscle_names"]) != n0:
    fail("undo did not remove the added muscles")
ed.kill()
print("PASS")
EOF
