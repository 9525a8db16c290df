#!/usr/bin/env bash
# What a new user hit, in the real editor window under Xvfb on the shipped library: dragging a
# letter's end retimes it by exactly as much time as the mouse moved at the timeline's scale
# (right and left, a letter that occurs more than once, and holding still changes nothing);
# Esc during the drag restores the duration; every inspector slider's range holds its value;
# recording the face onto a letter that has a pose asks first (Cancel keeps it, Replace is one
# undo step); leaving the Muscles tab disarms the Place-muscle tool; Esc during a slider drag
# restores the value; a button is greyed out by its action's check; the Help window (F1) lists
# the action table's keys.
set -euo pipefail
source "$(dirname "$0")/common.bash" "$@"
cp "$src/poses/ru.json" "$work/ru.json"

drive <<'EOF'
import os, subprocess, sys, time
from ui_driver import Editor, fail

work = os.environ["WORK"]
lib = os.path.join(work, "ru.json")
ed = Editor(os.environ["EDITOR_BIN"], [lib], work)
ed.wait(lambda m: m["state"]["path"] == lib, "the library")

def speak(text, letters):
    ed.type_into("Timeline/Text", text, lambda m: m["state"]["text"])
    ed.key("Return")
    m = ed.wait(lambda m: [s["key"] for s in m["state"]["sounds"] if s["kind"] == "letter"] == letters,
                "the timeline of " + text)
    # Speak builds the timeline without playing it (Speak starts playback is off).
    return ed.wait(lambda m: not m["state"]["playing"] and m["state"]["playhead"] == 0,
                   "the timeline at rest")

def pixels_per_second(m):
    """The timeline's scale as drawn: the segments span the whole phrase."""
    w = m["widgets"]
    n = len(m["state"]["sounds"])
    first, last = w["Timeline/segment 0"]["rect"], w["Timeline/segment %d" % (n - 1)]["rect"]
    return (last[0] + last[2] - first[0]) / m["state"]["duration"]

def length(m, k):
    s = m["state"]["sounds"][k]
    return s["end"] - s["start"]

def drag_end(k, dx, cancel=False):
    """Drags the end of sound k by dx pixels and holds still: returns the sound's lengths
    sampled over a second of holding (from fresh ui-maps), then releases (or presses Esc)."""
    x, y = ed.centre("Timeline/end %d" % k)
    ed.move(x, y)
    ed.xdo("mousedown", "1")
    time.sleep(0.25)
    for step in range(1, 7):
        ed.move(x + dx * step // 6, y)
    time.sleep(0.4)
    held = []
    for _ in range(4):
        held.append(length(ed.fresh(), k))
        time.sleep(0.25)
    if cancel:
        ed.key("Escape")
        time.sleep(0.3)
    ed.xdo("mouseup", "1")
    time.sleep(0.3)
    return held

def check_retime(text, letters, key, dx):
    m = speak(text, letters)
    k = [s["key"] for s in m["state"]["sounds"]].index(key)  # its first occurrence
    pps = pixels_per_second(m)
    old = length(m, k)
    letter = m["state"]["sounds"][k]["text"]
    held = drag_end(k, dx)
    m = ed.fresh()
    new = length(m, k)
    want = old + dx / pps
    print("%s: end of %s by %+d px at %.1f px/s: %.3f s -> %.3f s (want %.3f ± %.3f), held %s" %
          (text, letter, dx, pps, old, new, want, 1.5 / pps, ["%.4f" % h for h in held]))
    if abs(new - want) > 1.5 / pps:
        fail("the end of %s did not follow the mouse" % letter)
    if max(held) - min(held) > 1e-9 or abs(held[-1] - new) > 1e-9:
        fail("holding the drag still changed the duration")
    if not m["state"]["undo"].startswith("Retime"):
        fail("the retiming is not one undo step (undo: %r)" % m["state"]["undo"])
    ed.move(*ed.centre("Viewport/viewport"))
    ed.key("ctrl+z")
    ed.wait(lambda m: abs(length(m, k) - old) < 1e-9, "undo of the retiming")
    return k

# The first м of "Мама мыла раму" (м occurs four times: the phrase grows four times as much).
check_retime("Мама мыла раму", list("мамамылараму"), "м", 24)
# о of "Мы пошли домой" (three times), to the right and to the left.
letters = list("мыпошлидомой")
check_retime("Мы пошли домой", letters, "о", 6)
o = check_retime("Мы пошли домой", letters, "о", -6)

# Esc during a drag puts the duration back and leaves nothing to undo.
m = ed.fresh()
old, undo = length(m, o), m["state"]["undo"]
held = drag_end(o, 30, cancel=True)
m = ed.fresh()
print("Esc: held %.3f s, after Esc %.3f s (was %.3f s)" % (held[-1], length(m, o), old))
if not held[-1] > old + 0.05:
    fail("the drag before Esc did not retime")
if abs(length(m, o) - old) > 1e-9 or m["state"]["undo"] != undo:
    fail("Esc did not cancel the drag")

# Esc during a slider drag puts the value back.
ed.click("Library/Poses/pose list/а")
m = ed.wait(lambda m: m["state"]["selected_pose"] == "а", "pose а")
m = ed.fresh()
beta = next(k for k, w in m["widgets"].items()
            if k.startswith("Inspector/pose/") and w["label"] == "β0" and w["visible"])
muscle = beta.split("/")[2]
before, undo = m["state"]["selected_pose_muscles"][muscle]["beta0"], m["state"]["undo"]
x, y = ed.centre(beta)
ed.move(x, y)
ed.xdo("mousedown", "1")
time.sleep(0.25)
for step in range(1, 7):
    ed.move(x + 60 * step // 6, y)
m = ed.wait(lambda m: m["state"]["selected_pose_muscles"][muscle]["beta0"] != before, "the slider drag")
dragged = m["state"]["selected_pose_muscles"][muscle]["beta0"]
ed.key("Escape")
ed.xdo("mouseup", "1")
m = ed.wait(lambda m: m["state"]["selected_pose_muscles"][muscle]["beta0"] == before, "Esc to restore β0")
print("Esc on %s: β0 %.4f -> %.4f while dragged, back to %.4f" % (beta, before, dragged, before))
if m["state"]["undo"] != undo:
    fail("the cancelled slider drag left an undo step (%r)" % m["state"]["undo"])

# Buttons are greyed out by their action's check: Paste without a copied pose does nothing.
m = ed.fresh()
paste = m["widgets"]["Library/Poses/Paste"]["value"]
if paste != {"enabled": False, "action": "pose.paste"}:
    fail("Paste is not greyed out without a copy: %s" % paste)
revision = m["state"]["revision"]
ed.click("Library/Poses/Paste")
m = ed.fresh()
if m["state"]["revision"] != revision:
    fail("the greyed-out Paste changed the library")
ed.click("Library/Poses/Copy")
ed.wait(lambda m: m["widgets"]["Library/Poses/Paste"]["value"]["enabled"], "Paste to be enabled by Copy")

# The Help window lists the actions with their keys, from the same table.
ed.move(*ed.centre("Viewport/viewport"))
ed.key("F1")
m = ed.wait(lambda m: ed.find(m, "Help/keys of edit.undo") is not None, "the Help window")
keys = {k: m["widgets"]["Help/keys of " + k]["value"] for k in ("edit.undo", "edit.redo", "play.toggle", "file.save")}
print("Help:", keys)
if keys != {"edit.undo": "Ctrl+Z", "edit.redo": "Ctrl+Shift+Z, Ctrl+Y", "play.toggle": "Space",
            "file.save": "Ctrl+S"}:
    fail("the Help window's keys are not the action table's")
ed.move(*ed.centre("Viewport/viewport"))
ed.key("F1")
ed.wait(lambda m: ed.find(m, "Help/keys of edit.undo") is None, "F1 to close the Help window")

# Every slider of the inspector holds its value (а's β0 is -1.25, о's r0 0.26 and 0.28).
for key in ("а", "о"):
    ed.click("Library/Poses/pose list/" + key)
    m = ed.wait(lambda m: m["state"]["selected_pose"] == key, "pose " + key)
    m = ed.fresh()
    sliders = {k: w["value"] for k, w in m["widgets"].items()
               if k.startswith("Inspector/pose/") and w["kind"] == "slider"}
    outside = {k: v for k, v in sliders.items() if not v["min"] <= v["value"] <= v["max"]}
    print("pose %s: %d sliders, %d outside their range" % (key, len(sliders), len(outside)))
    if len(sliders) < 8 or outside:
        fail("sliders outside their range: %s" % outside)

# Recording onto a letter that has a pose asks first.
ed.click("Library/Poses/pose list/а")
m = ed.wait(lambda m: m["state"]["selected_pose"] == "а", "pose а")
a_before = m["state"]["selected_pose_muscles"]
ed.click("Library/Poses/pose list/о")
ed.wait(lambda m: m["state"]["selected_pose"] == "о", "pose о")
ed.click("Library/Poses/Record face as…")
ed.wait(lambda m: m["state"]["modal"] == "Record face", "the record popup")
ed.type_into("Record face/Letter", "а", lambda m: m["widgets"]["Record face/Letter"]["value"])
ed.key("Return")
m = ed.wait(lambda m: ed.find(m, "Record face/Replace") is not None, "the question to replace а")
revision = m["state"]["revision"]
ed.click("Record face/Cancel")
m = ed.wait(lambda m: m["state"]["modal"] == "", "the popup to close")
if m["state"]["revision"] != revision:
    fail("Cancel changed the library")
ed.click("Library/Poses/Record face as…")
ed.wait(lambda m: m["state"]["modal"] == "Record face", "the record popup again")
ed.type_into("Record face/Letter", "а", lambda m: m["widgets"]["Record face/Letter"]["value"])
ed.click("Record face/Record")
ed.wait(lambda m: ed.find(m, "Record face/Replace") is not None, "the question again")
ed.click("Record face/Replace")
m = ed.wait(lambda m: m["state"]["modal"] == "" and m["state"]["selected_pose"] == "а", "the replacement")
if m["state"]["selected_pose_muscles"] == a_before:
    fail("Replace did not record о's face onto а")
ed.move(*ed.centre("Viewport/viewport"))
ed.key("ctrl+z")
m = ed.wait(lambda m: m["state"]["selected_pose_muscles"] == a_before, "undo of the replacement")
print("record onto а: asked, Cancel kept it, Replace replaced it, undo restored it")

# The Place-muscle tool is disarmed by leaving the Muscles tab.
ed.click("Library/Muscles")
ed.click("Library/Muscles/Place on face")
ed.wait(lambda m: m["state"]["tool"] == "place muscle", "the place tool")
ed.click("Library/Poses")
ed.wait(lambda m: m["state"]["tool"] == "orbit", "leaving the tab to disarm the place tool")
print("leaving the Muscles tab disarmed Place muscle")
ed.kill()
print("PASS")
EOF
