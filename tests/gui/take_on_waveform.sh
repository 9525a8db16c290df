#!/usr/bin/env bash
# A take in the real editor window under Xvfb: File > Open audio reads a recording (an eSpeak
# "recording" of the phrase) as a new take of the text field's phrase and draws its waveform at
# once (before any alignment); Align aligns it, the waveform shows the phonemes' boundaries,
# each phoneme labelled with the pose it speaks ("m → м"), and a word row over it; a phoneme
# boundary dragged on the waveform moves (one undo step: undo puts it back, redo again); Esc
# during a drag puts the boundary back and leaves no undo step; a word's start dragged on the
# word row moves the word's edge, its phonemes and the touching neighbour's scaling along (one
# step). Save take writes the *.take.json (read back here: the word's number is in it). Then
# unsaved take edits ask before they are lost: Open take (Cancel), Open audio (Don't save: the
# dialog opens, Esc closes it), Quit (Save: saved, then quit). A fresh editor's File > Open take
# shows the phoneme and both word boundaries where they were dropped. Zoom and pan (issue 22
# item 8): the wheel zooms 1.25x a notch about the time under the cursor, Shift+wheel and the
# horizontal wheel pan a tenth of the view, a middle drag pans with the pointer, - = + zoom,
# Ctrl+F and the Fit button fit, none of it an undo step; four stacked (zero-length) phoneme
# boundaries spread apart under the cursor and each one is dragged, one undo step each. An
# English transcript for the Russian voice shows a hint naming both and what to do.
set -euo pipefail
source "$(dirname "$0")/common.bash" "$@"
cp "$src/tests/data/libraries/editor_face.json" "$work/lib.json"
espeak-ng -v ru -s 150 -w "$work/line.wav" "мама мыла раму"

drive <<'PY'
import json, os, sys, time
from ui_driver import Editor, fail

work = os.environ["WORK"]
lib, wav, takefile = (os.path.join(work, n) for n in ("lib.json", "line.wav", "line.take.json"))
env = {"ALSOFT_DRIVERS": "no-such-driver"}  # silent: the test is about the boundaries

shot = os.path.join(work, "shot.png")
ed = Editor(os.environ["EDITOR_BIN"], [lib, "--screenshot", shot], work, env)
ed.wait(lambda m: m["state"]["path"] == lib, "the library")
ed.type_into("Timeline/Text", "мама мыла раму", lambda m: m["state"]["text"])
ed.click("Menu/File")
ed.click("Menu/File/Open audio…")
ed.wait(lambda m: m["state"]["modal"] == "file dialog", "the Open audio dialog")
ed.type_into("file dialog/##path", wav, lambda m: m["widgets"]["file dialog/##path"]["value"])
ed.key("Return")
m = ed.wait(lambda m: m["state"]["take"] and m["state"]["modal"] == "", "the recording as a take")
take = m["state"]["take"]
print("take: %.2f s of %r, voice %s" % (take["seconds"], take["transcript"], take["voice"]))
if take["transcript"] != "мама мыла раму" or take["aligned"]:
    fail("the new take should hold the phrase and no alignment yet: %r" % take)
# The recording's waveform shows before Align, on the recording's time.
m = ed.wait(lambda m: "Timeline/waveform" in m["widgets"], "the waveform before Align")
if abs(m["widgets"]["Timeline/waveform"]["value"]["seconds"] - take["seconds"]) > 1e-6 or \
        abs(m["state"]["duration"] - take["seconds"]) > 1e-3:
    fail("the unaligned waveform is not the recording: %r" % m["widgets"]["Timeline/waveform"])

ed.click("Menu/Playback")
ed.click("Menu/Playback/Align")
m = ed.wait(lambda m: m["state"]["take"]["aligned"] and "Timeline/waveform" in m["widgets"],
            "the alignment on the waveform", timeout=60)
phonemes = m["state"]["take"]["phonemes"]
print("aligned:", " ".join("%s@%.3f" % (p["mnemonic"], p["start"]) for p in phonemes))
if len(phonemes) < 8:
    fail("too few phonemes aligned: %r" % phonemes)
if abs(m["state"]["duration"] - m["state"]["take"]["seconds"]) > 1e-6:
    fail("the timeline is not the recording's time")
# The take says which aligner made it (Russian: eSpeak NG + DTW) and marks its low-confidence
# spans on the waveform, one marker a span, where the span is.
take = m["state"]["take"]
shown = m["widgets"].get("Timeline/aligner", {}).get("value") or {}
print("aligner:", shown.get("text"), "spans:", take["low_confidence"])
if take["aligner"] != "dtw" or shown.get("aligner") != "dtw" or \
        not shown.get("text", "").startswith("aligner dtw") or \
        shown.get("low_confidence") != len(take["low_confidence"]):
    fail("the take panel does not say the aligner and its spans: %r, %r" % (shown, take))
markers = sorted((w["value"]["start"], w["value"]["end"]) for k, w in m["widgets"].items()
                 if k.startswith("Timeline/low confidence "))
if markers != sorted((s, e) for s, e in take["low_confidence"]):
    fail("the low-confidence markers are not the take's spans: %r vs %r" %
         (markers, take["low_confidence"]))
# Each phoneme on the waveform is labelled "mnemonic → pose" (where it speaks a pose).
labels = [w["value"]["label"] for k, w in sorted(m["widgets"].items())
          if k.startswith("Timeline/phoneme ")]
print("labels:", ", ".join(labels))
if len(labels) != len(phonemes) or "m → м" not in labels or \
        any(" → " in l and l.split(" → ")[1] not in "аылмру" for l in labels):
    fail("the phonemes are not labelled with their poses: %r" % labels)
# "мама" has a letter per phoneme: its segments on the timeline are the phonemes' too.
segments = [w["value"] for k, w in m["widgets"].items() if k.startswith("Timeline/segment ")]
if not any(v["phoneme"] == "m" and v["key"] == "м" for v in segments):
    fail("no timeline segment is the phoneme m spoken as м: %r" % segments)

# Drag the start of the third phoneme 25 px to the right.
boundaries = {k: w for k, w in m["widgets"].items() if k.startswith("Timeline/boundary ")}
key = next(k for k, w in sorted(boundaries.items(), key=lambda kw: kw[1]["value"]["time"])
           if w["value"]["phoneme"] == 2 and w["value"]["edge"] == "start")
before = boundaries[key]["value"]["time"]
x, y, w, h = m["widgets"]["Timeline/timeline"]["rect"]
seconds_per_px = m["state"]["duration"] / (w - 12)
ed.drag(key, 25, fy=0.7)
# The drag is over (the mouse let go) when its undo step exists.
m = ed.wait(lambda m: m["state"]["take"]["corrections"] == 1 and
            m["state"]["undo"].startswith("Move boundary"), "the boundary drag, one undo step")
after = m["state"]["take"]["phonemes"][2]["start"]
print("phoneme 2 starts at %.3f s -> %.3f s (25 px = %.3f s)" % (before, after, 25 * seconds_per_px))
if abs((after - before) - 25 * seconds_per_px) > 3 * seconds_per_px:
    fail("the boundary did not follow the mouse")
# Look at the waveform with its boundaries (ARTICULA_GUI_SHOTS: keep it there).
keep = os.environ.get("ARTICULA_GUI_SHOTS")
ed.screenshot(shot, os.path.join(keep, "take_waveform.png") if keep else None)
ed.move(*ed.centre("Viewport/viewport"))
ed.key("ctrl+z")
m = ed.wait(lambda m: m["state"]["take"]["corrections"] == 0, "undo of the drag")
if abs(m["state"]["take"]["phonemes"][2]["start"] - before) > 1e-9:
    fail("undo did not put the boundary back")
ed.key("ctrl+shift+z")
m = ed.wait(lambda m: m["state"]["take"]["corrections"] == 1, "redo of the drag")
if abs(m["state"]["take"]["phonemes"][2]["start"] - after) > 1e-9:
    fail("redo did not move the boundary again")

# Esc during a boundary drag: the boundary goes back, no undo step is left.
m = ed.fresh()
k5 = next(k for k, w in m["widgets"].items() if k.startswith("Timeline/boundary ") and
          w["value"]["phoneme"] == 5 and w["value"]["edge"] == "start")
was5, undo_before = m["state"]["take"]["phonemes"][5]["start"], m["state"]["undo"]
x, y = ed.centre(k5, fy=0.7)
ed.move(x, y)
ed.xdo("mousedown", "1")
time.sleep(0.25)
for step in range(1, 7):
    ed.move(x + 20 * step // 6, y)
held = ed.wait(lambda m: m["state"]["take"]["phonemes"][5]["start"] > was5 + 5 * seconds_per_px,
               "the boundary held in a drag")["state"]["take"]["phonemes"][5]["start"]
ed.key("Escape")
time.sleep(0.3)
ed.xdo("mouseup", "1")
m = ed.fresh()
print("Esc: phoneme 5 start %.3f -> held %.3f -> %.3f after Esc" %
      (was5, held, m["state"]["take"]["phonemes"][5]["start"]))
if m["state"]["take"]["phonemes"][5]["start"] != was5 or m["state"]["undo"] != undo_before or \
        m["state"]["take"]["corrections"] != 1:
    fail("Esc did not cancel the boundary drag: %r, undo %r" %
         (m["state"]["take"]["phonemes"][5], m["state"]["undo"]))

# A word's start dragged on the word row: 20 px right, its phonemes scale into the new span.
def word_phonemes(take, w):
    return [p for p in take["phonemes"] if p["word"] == w]

take0 = m["state"]["take"]
w0, w1 = take0["words"][0], take0["words"][1]
touching = abs(w0["end"] - w1["start"]) < 1e-9
fractions = lambda take: [(p["start"] - take["words"][1]["start"]) /
                          (take["words"][1]["end"] - take["words"][1]["start"])
                          for p in word_phonemes(take, 1)]
before_fractions = fractions(take0)
ed.drag("Timeline/word start 1", 20, fx=0.6)
m = ed.wait(lambda m: m["state"]["undo"].startswith("Move start of word"),
            "the word drag, one undo step")
take1 = m["state"]["take"]
moved = take1["words"][1]["start"]
print("word %r starts at %.3f s -> %.3f s (20 px = %.3f s), %s" %
      (w1["text"], w1["start"], moved, 20 * seconds_per_px,
       "touching %r" % w0["text"] if touching else "after a pause"))
if w1["text"] != "мыла" or abs((moved - w1["start"]) - 20 * seconds_per_px) > 3 * seconds_per_px:
    fail("the word's start did not follow the mouse: %r -> %r" % (w1, take1["words"][1]))
if max(abs(a - b) for a, b in zip(before_fractions, fractions(take1))) > 1e-6:
    fail("the word's phonemes did not scale with it: %r -> %r" %
         (before_fractions, fractions(take1)))
if touching and abs(take1["words"][0]["end"] - moved) > 1e-9:
    fail("the touching neighbour's end did not follow: %r" % take1["words"][0])
if take1["corrections"] != 2:
    fail("the word drag should add one correction: %d" % take1["corrections"])
first1 = next(k for k, p in enumerate(take1["phonemes"]) if p["word"] == 1)
p2 = take1["phonemes"][2]["start"]  # phoneme 2 is in the touching word "мама": it moved

# Save the take; the file holds the moved word.
ed.click("Menu/File")
ed.click("Menu/File/Save take")
ed.wait(lambda m: m["state"]["modal"] == "file dialog", "the Save take dialog")
ed.type_into("file dialog/##path", takefile, lambda m: m["widgets"]["file dialog/##path"]["value"])
ed.key("Return")
m = ed.wait(lambda m: m["state"]["take"]["path"] == takefile and not m["state"]["take"]["dirty"],
            "the take saved")
saved = json.load(open(takefile, encoding="utf-8"))
print("saved take: %d corrections, word 1 from %.6f s" %
      (len(saved["corrections"]), saved["alignment"]["words"][1]["start"]))
if abs(saved["alignment"]["words"][1]["start"] - moved) > 2e-6 or \
        abs(saved["alignment"]["phonemes"][first1]["start"] - moved) > 2e-6 or \
        not any(c["phoneme"] == first1 and c["edge"] == "start" and abs(c["time"] - moved) < 2e-6
                for c in saved["corrections"]):
    fail("the saved take does not hold the word's start: %r" % saved["corrections"])

# An edit after saving (the word's end 15 px left), then what would lose it asks first.
ed.drag("Timeline/word end 1", -15, fx=0.4)
m = ed.wait(lambda m: m["state"]["take"]["dirty"] and
            m["state"]["undo"].startswith("Move end of word"), "the word's end dragged")
end1 = m["state"]["take"]["words"][1]["end"]
ed.click("Menu/File")
ed.click("Menu/File/Open take…")
ed.wait(lambda m: m["state"]["modal"] == "Unsaved take", "the unsaved-take question (Open take)")
ed.click("Unsaved take/Cancel")
m = ed.wait(lambda m: m["state"]["modal"] == "", "Cancel")
if not m["state"]["take"]["dirty"] or m["state"]["take"]["words"][1]["end"] != end1:
    fail("Cancel should leave the take as it was")
ed.click("Menu/File")
ed.click("Menu/File/Open audio…")
ed.wait(lambda m: m["state"]["modal"] == "Unsaved take", "the unsaved-take question (Open audio)")
ed.click("Unsaved take/Don't save")
ed.wait(lambda m: m["state"]["modal"] == "file dialog", "the Open audio dialog after Don't save")
ed.key("Escape")
m = ed.wait(lambda m: m["state"]["modal"] == "", "the dialog closed")
if not m["state"]["take"]["dirty"]:
    fail("closing the dialog should leave the take open")
ed.key("ctrl+q")
ed.wait(lambda m: m["state"]["modal"] == "Unsaved take", "the unsaved-take question (Quit)")
ed.click("Unsaved take/Save")
ed.wait_exit()
saved = json.load(open(takefile, encoding="utf-8"))
print("saved on quit: word 1 ends at %.6f s" % saved["alignment"]["words"][1]["end"])
if abs(saved["alignment"]["words"][1]["end"] - end1) > 2e-6:
    fail("Save on quit did not save the take")

os.remove(os.path.join(work, "ui.json"))
ed = Editor(os.environ["EDITOR_BIN"], [lib, "--screenshot", shot], work, env)
ed.wait(lambda m: m["state"]["path"] == lib, "the library again")
ed.click("Menu/File")
ed.click("Menu/File/Open take…")
ed.wait(lambda m: m["state"]["modal"] == "file dialog", "the Open take dialog")
ed.type_into("file dialog/##path", takefile, lambda m: m["widgets"]["file dialog/##path"]["value"])
ed.key("Return")
# (The frame that opens the take drew the timeline before it: wait for one that draws it.)
m = ed.wait(lambda m: m["state"]["take"] and m["state"]["take"]["aligned"] and
            "Timeline/waveform" in m["widgets"], "the reopened take on the waveform")
again = m["state"]["take"]["phonemes"][2]["start"]
word1 = m["state"]["take"]["words"][1]
print("reopened: phoneme 2 starts at %.3f s, word 1 spans %.3f-%.3f s" %
      (again, word1["start"], word1["end"]))
if abs(word1["start"] - moved) > 2e-6 or abs(word1["end"] - end1) > 2e-6 or \
        m["state"]["take"]["corrections"] != 3:
    fail("the word's dropped boundaries did not stick: %r" % word1)
if abs(again - p2) > 1e-6:
    fail("the dropped phoneme boundary did not stick")

# Zoom and pan (view state: no undo step). The wheel zooms about the time under the cursor.
def view(m):
    return m["widgets"]["Timeline/timeline view"]["value"]

def view_rect(m):
    return m["widgets"]["Timeline/timeline view"]["rect"]

m = ed.fresh()
undo_before = m["state"]["undo"]
v0 = view(m)
if not v0["fitted"] or abs(v0["end"] - m["state"]["duration"]) > 1e-9:
    fail("the timeline does not start fitted: %r" % v0)
vx, vy, vw, vh = view_rect(m)
fx = 0.3
cursor_t = v0["start"] + fx * (v0["end"] - v0["start"])
ed.wheel("Timeline/waveform", 2, fx=fx)
m = ed.wait(lambda m: not view(m)["fitted"], "the wheel to zoom in")
v1 = view(m)
span0, span1 = v0["end"] - v0["start"], v1["end"] - v1["start"]
under = v1["start"] + fx * span1
print("wheel: %.3f-%.3f s -> %.3f-%.3f s; %.3f s under the cursor -> %.3f s" %
      (v0["start"], v0["end"], v1["start"], v1["end"], cursor_t, under))
if abs(span1 - span0 / 1.25 ** 2) > 1e-6 or abs(under - cursor_t) > 2 * v1["seconds_per_pixel"]:
    fail("the wheel did not zoom 1.25x a notch about the cursor: %r -> %r" % (v0, v1))
# The waveform and the boundaries are drawn at the zoomed scale.
bkeys = [k for k in m["widgets"] if k.startswith("Timeline/boundary ")]
bk = next(k for k in bkeys if v1["start"] < m["widgets"][k]["value"]["time"] < v1["end"])
bx = m["widgets"][bk]["rect"][0] + m["widgets"][bk]["rect"][2] / 2
want = vx + (m["widgets"][bk]["value"]["time"] - v1["start"]) / v1["seconds_per_pixel"]
if abs(bx - want) > 1.5:
    fail("boundary %s drawn at x %.1f, the zoomed view puts it at %.1f" % (bk, bx, want))
# Shift+wheel and the horizontal wheel pan (a notch: a tenth of the view); so does a middle drag.
ed.wheel("Timeline/waveform", -1, fx=fx, modifier="shift")
m = ed.wait(lambda m: view(m)["start"] > v1["start"] + 1e-6, "Shift+wheel to pan later")
v2 = view(m)
if abs((v2["start"] - v1["start"]) - 0.1 * span1) > 1e-6:
    fail("Shift+wheel panned %.4f s, a tenth of the view is %.4f s" %
         (v2["start"] - v1["start"], 0.1 * span1))
ed.wheel("Timeline/waveform", 1, fx=fx, horizontal=True)
m = ed.wait(lambda m: view(m)["start"] < v2["start"] - 1e-6, "the horizontal wheel to pan back")
v3 = view(m)
ed.drag("Timeline/waveform", -60, fx=0.5, fy=0.5, button="2")
m = ed.wait(lambda m: view(m)["start"] > v3["start"] + 1e-6, "a middle drag to pan")
v4 = view(m)
moved_px = (v4["start"] - v3["start"]) / v4["seconds_per_pixel"]
print("pan: Shift+wheel %.3f s, horizontal wheel back to %.3f s, middle drag %.0f px" %
      (v2["start"] - v1["start"], v3["start"], moved_px))
if abs(moved_px - 60) > 3:
    fail("a 60 px middle drag panned %.1f px" % moved_px)
# Keys: - and = zoom out and in (about the playhead), Ctrl+F fits; and the Fit button.
ed.move(*ed.centre("Timeline/waveform"))
ed.key("minus")  # twice the view's span is more than the timeline: all of it
m = ed.wait(lambda m: view(m)["fitted"], "- to zoom out to the whole timeline")
ed.key("equal")
m = ed.wait(lambda m: abs((view(m)["end"] - view(m)["start"]) - span0 / 2) < 1e-6, "= to zoom in")
ed.key("ctrl+f")
m = ed.wait(lambda m: view(m)["fitted"], "Ctrl+F to fit")
ed.key("plus", "plus")
m = ed.wait(lambda m: abs((view(m)["end"] - view(m)["start"]) - span0 / 4) < 1e-6, "+ + to zoom in")
ed.click("Timeline/timeline fit")
m = ed.wait(lambda m: view(m)["fitted"], "the Fit button")
if m["state"]["undo"] != undo_before or m["state"]["take"]["dirty"]:
    fail("zoom and pan made an undo step or an edit: %r" % m["state"]["undo"])

# Stacked boundaries: four zero-length phonemes at one time (as an align can leave them).
# Under the cursor they spread apart, each one can be dragged, one undo step each.
stacked = json.load(open(takefile, encoding="utf-8"))
ph = stacked["alignment"]["phonemes"]
j = len(ph) - 6
at = ph[j]["end"]
for q in range(j + 1, j + 4):
    ph[q]["start"] = ph[q]["end"] = at
ph[j + 4]["start"] = at
stacked["corrections"] = [c for c in stacked["corrections"] if c["phoneme"] < j]
stackfile = os.path.join(work, "stacked.take.json")
json.dump(stacked, open(stackfile, "w", encoding="utf-8"))
ed.click("Menu/File")
ed.click("Menu/File/Open take…")
ed.wait(lambda m: m["state"]["modal"] == "file dialog", "the Open take dialog (stacked)")
ed.type_into("file dialog/##path", stackfile, lambda m: m["widgets"]["file dialog/##path"]["value"])
ed.key("Return")
def stack(m):
    return sorted((w for k, w in m["widgets"].items() if k.startswith("Timeline/boundary ") and
                   abs(w["value"]["time"] - at) < 1e-9), key=lambda w: w["value"]["phoneme"])

# The state can show the new take a frame before the timeline has drawn its boundaries (on a
# loaded machine): wait for the drawing too.
m = ed.wait(lambda m: m["state"]["take"] and m["state"]["take"]["aligned"] and
            abs(m["state"]["take"]["phonemes"][j + 2]["end"] - at) < 1e-9 and
            "Timeline/waveform" in m["widgets"] and len(stack(m)) >= 4, "the stacked take")

def centre_x(w):
    return w["rect"][0] + w["rect"][2] / 2.0

xs = [centre_x(w) for w in stack(m)]
print("stacked at %.3f s: boundaries at x %s" % (at, xs))
if len(xs) != 4 or max(xs) - min(xs) > 1:
    fail("the take does not stack four boundaries at one x: %r" % xs)
ed.move(int(xs[0]), int(m["widgets"]["Timeline/waveform"]["rect"][1] + 10))
m = ed.wait(lambda m: all(w["value"]["spread"] for w in stack(m)), "the stack spread under the cursor")
spread = stack(m)
sx = [centre_x(w) for w in spread]
print("spread: x %s (phonemes %s)" % (sx, [w["value"]["phoneme"] for w in spread]))
if any(b - a <= 12 for a, b in zip(sx, sx[1:])):
    fail("the spread boundaries are not a grab zone apart: %r" % sx)
ed.screenshot(shot, os.path.join(keep, "take_spread.png") if keep else None)
fixes = m["state"]["take"]["corrections"]
for n, w in enumerate(spread):
    # Each of them in turn, from the right: grabbed where it is spread, dragged right.
    target = spread[len(spread) - 1 - n]
    k = next(key for key, v in ed.fresh()["widgets"].items() if v is not None and
             key.startswith("Timeline/boundary ") and
             v["value"]["phoneme"] == target["value"]["phoneme"] and
             v["value"]["edge"] == target["value"]["edge"])
    ed.move(int(centre_x(ed.widget(k))), int(ed.widget(k)["rect"][1] + 10))
    ed.drag(k, 40 - 8 * n, fy=0.1)
    q = target["value"]["phoneme"]
    m = ed.wait(lambda m: m["state"]["take"]["phonemes"][q]["start"] > at + 1e-4,
                "stacked phoneme %d's start dragged" % q)
    print("phoneme %d (%s) starts at %.3f s" %
          (q, target["value"]["mnemonic"], m["state"]["take"]["phonemes"][q]["start"]))
if m["state"]["take"]["corrections"] != fixes + len(spread):
    fail("four drags left %d fixes, %d before" % (m["state"]["take"]["corrections"], fixes))
ed.move(*ed.centre("Viewport/viewport"))
ed.key("ctrl+z")
m = ed.wait(lambda m: m["state"]["take"]["corrections"] == fixes + len(spread) - 1 and
            abs(m["state"]["take"]["phonemes"][spread[0]["value"]["phoneme"]]["start"] - at) < 1e-9,
            "the last drag undone (one step)")

# English text for this Russian recording and voice: a hint names both and what to do.
if "Timeline/language hint" in ed.fresh()["widgets"]:
    fail("a language hint for a Russian transcript read by ru")
ed.type_into("Timeline/Text", "hello world", lambda m: m["state"]["text"])
m = ed.wait(lambda m: "Timeline/language hint" in m["widgets"], "the language hint")
hint = m["widgets"]["Timeline/language hint"]["value"]
print("hint:", hint)
if "Latin" not in hint or "voice is ru" not in hint or "poses/en.json" not in hint:
    fail("the hint does not name the transcript's letters, the voice and what to do: %r" % hint)
ed.key("ctrl+q")
ed.wait(lambda m: m["state"]["modal"] == "Unsaved take", "the unsaved-take question")
ed.click("Unsaved take/Don't save")
ed.wait_exit()
print("ok")
PY
