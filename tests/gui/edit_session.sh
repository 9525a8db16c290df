#!/usr/bin/env bash
# A whole authoring session in the real editor window under Xvfb, driven with xdotool:
# open a library, select a pose, drag a slider, undo it, drag it again, type a Cyrillic phrase,
# Speak, scrub the timeline, take a screenshot (non-blank, the head in the viewport), Save As
# a new file (which `articula validate`s and holds the change), then quit: with unsaved
# changes the editor asks first (Cancel keeps it open, Don't save quits).
set -euo pipefail
source "$(dirname "$0")/common.bash" "$@"
mkdir -p "$work/out"
if [ -f "$src/poses/ru.json" ]; then
  cp "$src/poses/ru.json" "$work/lib.json"
else
  cp "$src/tests/data/libraries/editor_face.json" "$work/lib.json"
fi

drive <<'EOF'
import json, os, subprocess, sys
from ui_driver import Editor, fail, pixel, is_skin

work = os.environ["WORK"]
lib_path = os.path.join(work, "lib.json")
with open(lib_path, encoding="utf-8") as f:
    lib = json.load(f)
muscle = next(m["name"] for m in lib["muscles"] if "mirror_of" not in m)
pose = "м" if any(p["key"] == "м" for p in lib["poses"]) else lib["poses"][-1]["key"]
def saved_value(doc):
    p = next(p for p in doc["poses"] if p["key"] == pose)
    return p["muscles"].get(muscle, {}).get("beta0", 0.0)
original = saved_value(lib)

ed = Editor(os.environ["EDITOR_BIN"], [lib_path, "--screenshot", os.path.join(work, "shot.png")], work)
m = ed.wait(lambda m: m["state"]["path"].endswith("lib.json"), "the library to open")
if m["state"]["dirty"]:
    fail("a freshly opened library is dirty")

# Select the pose.
ed.click("Library/Poses/pose list/" + pose)
ed.wait(lambda m: m["state"]["selected_pose"] == pose, "pose %s selected" % pose)

# Drag its first muscle's β0 slider: one drag, one undo step.
slider = "Inspector/pose/%s/β0" % muscle
def live(m):
    return m["state"]["selected_pose_muscles"].get(muscle, {}).get("beta0", 0.0)
ed.drag(slider, 70, fx=0.3)
m = ed.wait(lambda m: abs(live(m) - original) > 1e-3 and m["state"]["dirty"]
            and m["state"]["title"].startswith("•") and m["state"]["undo"] != "",
            "the slider drag to change β0 (and its release to close the undo step)")
dragged = live(m)
undo_name = m["state"]["undo"]
print("dragged β0 %.4f -> %.4f (%s)" % (original, dragged, undo_name))
if muscle not in undo_name:
    fail("the undo step is not named after the muscle: " + undo_name)

ed.move(*ed.centre("Viewport/viewport"))
ed.key("ctrl+z")
m = ed.wait(lambda m: abs(live(m) - original) < 1e-9 and not m["state"]["dirty"],
            "undo to restore β0 and make the library clean")
if m["state"]["undo"] != "":
    fail("one drag left more than one undo step: " + m["state"]["undo"])
if m["state"]["redo"] != undo_name:
    fail("redo should offer the drag back, got " + m["state"]["redo"])

# The change to keep.
ed.drag(slider, -60, fx=0.7)
m = ed.wait(lambda m: abs(live(m) - original) > 1e-3 and m["state"]["undo"] != "",
            "the second drag")
kept = live(m)

# Type a Cyrillic phrase and speak it.
phrase = "мама мыла"
ed.type_into("Timeline/Text", phrase, lambda m: m["state"]["text"])
ed.click("Timeline/Speak")
m = ed.wait(lambda m: m["state"]["spoken_text"] == phrase and len(m["state"]["sounds"]) > 4,
            "Speak to build the timeline")
letters = "".join(s["text"] for s in m["state"]["sounds"] if s["kind"] == "letter")
print("sounds:", letters)

# Scrub: press in the curve area at 50% of the timeline.
ed.click("Timeline/timeline", fx=0.5, fy=0.8)
m = ed.wait(lambda m: not m["state"]["playing"] and m["state"]["face_source"] == "timeline"
            and abs(m["state"]["playhead"] - m["state"]["duration"] / 2) < 0.15 * m["state"]["duration"],
            "scrubbing to the middle")
print("playhead %.3f of %.3f s, sound %d" % (m["state"]["playhead"], m["state"]["duration"],
                                              m["state"]["current_sound"]))

# The screenshot shows the head in the viewport.
img = ed.screenshot(os.path.join(work, "shot.png"))
w, h, rows = img
x, y, vw, vh = ed.widget("Viewport/viewport")["rect"]
skin = total = 0
for yy in range(y + vh // 4, y + 3 * vh // 4, 4):
    for xx in range(x + vw // 3, x + 2 * vw // 3, 4):
        total += 1
        skin += is_skin(pixel(img, xx, yy))
colours = {pixel(img, xx, yy) for yy in range(0, h, 16) for xx in range(0, w, 16)}
print("screenshot %dx%d: %d distinct colours, %.0f%% skin in the viewport centre"
      % (w, h, len(colours), 100.0 * skin / total))
if len(colours) < 50:
    fail("the screenshot looks blank")
if skin < 0.3 * total:
    fail("the viewport centre does not show the head")

# Save As a new file.
target = os.path.join(work, "out", "saved.json")
ed.key("ctrl+shift+s")
ed.wait(lambda m: m["state"]["modal"] == "file dialog", "the Save As dialog")
ed.type_into("file dialog/##path", target, lambda m: m["widgets"]["file dialog/##path"]["value"])
ed.key("Return")
m = ed.wait(lambda m: m["state"]["path"] == target and not m["state"]["dirty"]
            and m["state"]["modal"] == "", "Save As to finish")
if m["state"]["title"].startswith("•"):
    fail("the title still shows unsaved changes")
r = subprocess.run([os.environ["CLI_BIN"], "validate", target], capture_output=True, text=True)
print(r.stdout.strip())
if r.returncode != 0:
    fail("the saved library does not validate: " + r.stdout + r.stderr)
with open(target, encoding="utf-8") as f:
    saved = json.load(f)
if abs(saved_value(saved) - kept) > 1e-6:
    fail("the saved file holds β0 %r, the editor showed %r" % (saved_value(saved), kept))
if abs(saved_value(saved) - original) < 1e-3:
    fail("the saved file does not hold the change")

# Quit with unsaved changes: asked first; Cancel keeps the editor, Don't save quits.
ed.drag(slider, 40, fx=0.5)
ed.wait(lambda m: m["state"]["dirty"], "another change")
ed.move(*ed.centre("Viewport/viewport"))
ed.key("ctrl+q")
ed.wait(lambda m: m["state"]["modal"] == "Unsaved changes", "the unsaved-changes question")
ed.click("Unsaved changes/Cancel")
ed.wait(lambda m: m["state"]["modal"] == "" and m["state"]["dirty"], "Cancel to keep editing")
ed.key("ctrl+q")
ed.wait(lambda m: m["state"]["modal"] == "Unsaved changes", "the question again")
ed.click("Unsaved changes/Don't save")
rc = ed.wait_exit()
if rc != 0:
    fail("the editor exited with %d" % rc)
with open(target, encoding="utf-8") as f:
    if abs(saved_value(json.load(f)) - kept) > 1e-6:
        fail("Don't save changed the saved file")
leftovers = os.listdir(os.path.join(work, "state", "recovery")) if os.path.isdir(
    os.path.join(work, "state", "recovery")) else []
if leftovers:
    fail("recovery files left after a deliberate quit: %s" % leftovers)
print("PASS")
EOF
