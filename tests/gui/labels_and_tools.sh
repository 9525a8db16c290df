#!/usr/bin/env bash
# What a new user tripped on (issue 22), in the real window under Xvfb:
# - every shipped library's pose keys (IPA in English: ɪ ɛ ʌ ɔ ʊ ə ɝ ː θ ð ʃ ʒ ɹ ŋ; Cyrillic;
#   Ukrainian ʼ) are drawn from the font atlas: no label of the pose list, the timeline's
#   segments or the phonemes' labels has a character the atlas lacks (ImGui's "?");
# - the Place tool disarms (back to Orbit) when another muscle or a pose is selected, so an
#   orbit drag can no longer move the muscle it was armed for;
# - after Speak the viewport says it shows the timeline at t; dragging a pose's slider shows
#   that pose (and says so), instead of leaving the timeline's face on screen;
# - a pause's retime is named by its kind in Undo ("Retime the comma pause", not "Retime , ");
# - Loop, Speed and Blend stay where they are when Play becomes Pause;
# - an idle editor's frame time is that of its drawn frames, not of the waits between them;
# - "Redid …" leaves the status line with the next edit;
# - α0, β0, r0 and σ say in a tooltip what they do, in words and units;
# - a value set by a slider is saved as its shortest decimal (0.451, not 0.451000005);
# - Speak does not start playback unless Playback › Speak starts playback is chosen (saved
#   with the settings at once);
# - a click on a slider keeps its value, Ctrl+click types one, and the range a slider was
#   dragged on stays after the release;
# - a number the letters cannot speak is reported as such at its line:column, and a long
#   status message is cut short of the frame time;
# - a pose recorded with Record face as… is scrolled into view in the pose list.
set -euo pipefail
source "$(dirname "$0")/common.bash" "$@"
for l in en ru uk; do cp "$src/poses/$l.json" "$work/$l.json"; done

drive <<'PY'
import json, os, time
from ui_driver import Editor, fail

work = os.environ["WORK"]
env = {"ALSOFT_DRIVERS": "no-such-driver"}

def missing(m):
    return {k: w["missing_glyphs"] for k, w in m["widgets"].items() if "missing_glyphs" in w}

def tools(ed):
    ed.click("Library/Muscles")
    ed.click("Library/Muscles/muscle list/jaw_open")
    ed.click("Library/Muscles/Place on face")
    ed.wait(lambda m: m["state"]["tool"] == "place muscle", "the Place tool armed")
    ed.click("Library/Muscles/muscle list/upper_lip")
    m = ed.wait(lambda m: m["state"]["selected_muscle"] == "upper_lip", "upper_lip selected")
    if m["state"]["tool"] != "orbit":
        fail("selecting another muscle left the tool %r" % m["state"]["tool"])
    print("tool after selecting another muscle:", m["state"]["tool"], "-", m["state"]["status"])
    # Armed again, the selected muscle stays: Place stays armed while nothing else is selected.
    ed.click("Library/Muscles/Place on face")
    m = ed.wait(lambda m: m["state"]["tool"] == "place muscle", "the Place tool armed again")
    m = ed.fresh()
    if m["state"]["tool"] != "place muscle":
        fail("the Place tool disarmed with nothing else selected")
    ed.click("Library/Poses")
    ed.click("Library/Poses/pose list/ɪ")
    m = ed.wait(lambda m: m["state"]["selected_pose"] == "ɪ", "the pose ɪ selected")
    if m["state"]["tool"] != "orbit":
        fail("selecting a pose left the tool %r" % m["state"]["tool"])

    ed.type_into("Timeline/Text", "hi", lambda m: m["state"]["text"])
    ed.key("Return")
    # Speak does not play unless the user chose so (Playback › Speak starts playback).
    ed.wait(lambda m: m["state"]["spoken_text"] == "hi" and m["state"]["duration"] > 0, "the phrase")
    time.sleep(0.5)
    m = ed.fresh()
    if m["state"]["playing"] or m["state"]["playhead"] != 0 or m["state"]["speak_plays"]:
        fail("Speak started playback with the choice off: playing %r, playhead %r" %
             (m["state"]["playing"], m["state"]["playhead"]))
    ed.click("Menu/Playback")
    ed.click("Menu/Playback/Speak starts playback")
    ed.wait(lambda m: m["state"]["speak_plays"], "Speak starts playback chosen")
    with open(os.path.join(work, "config", "editor.json"), encoding="utf-8") as f:
        if json.load(f).get("speak_plays") is not True:
            fail("the choice is not saved with the settings")
    ed.click("Timeline/Speak")
    ed.wait(lambda m: m["state"]["playing"] or m["state"]["playhead"] > 0, "Speak to play")
    m = ed.wait(lambda m: m["state"]["face_source"] == "timeline" and not m["state"]["playing"] and
                m["widgets"]["Viewport/showing"]["value"].startswith("Showing: timeline at"),
                "the spoken phrase played out")
    print(m["widgets"]["Viewport/showing"]["value"])
    ed.drag("Inspector/pose/jaw_open/β0", 30)
    m = ed.wait(lambda m: m["state"]["undo"].startswith("Change jaw_open of ɪ β0"), "the slider drag")
    ed.key("ctrl+z")
    ed.wait(lambda m: m["state"]["status"].startswith("Undid"), "the undo")
    ed.key("ctrl+shift+z")
    ed.wait(lambda m: m["state"]["status"].startswith("Redid"), "the redo")
    ed.drag("Inspector/pose/jaw_open/α0", 20)
    m = ed.wait(lambda m: m["state"]["undo"].startswith("Change jaw_open of ɪ α0"), "the next edit")
    if m["state"]["status"].startswith("Redid") or \
            m["widgets"]["Status/status"]["value"].startswith("Redid"):
        fail("the status line still says %r after the next edit" % m["state"]["status"])
    for slider, words in (("α0", "radians"), ("β0", "radians"), ("r0", "head units"), ("σ", "grid")):
        x, y = ed.centre("Inspector/pose/jaw_open/" + slider)
        ed.move(x, y)
        m = ed.wait(lambda m: "Inspector/pose/jaw_open/tooltip" in m["widgets"] and
                    m["widgets"]["Inspector/pose/jaw_open/tooltip"]["value"].startswith(slider + ":"),
                    "the tooltip of " + slider)
        tip = m["widgets"]["Inspector/pose/jaw_open/tooltip"]["value"]
        if words not in tip:
            fail("the tooltip of %s does not say its unit: %r" % (slider, tip))
    print("σ's tooltip:", tip.split("\n")[0])
    ed.key("ctrl+s")
    ed.wait(lambda m: not m["state"]["dirty"], "the save")
    with open(m["state"]["path"], encoding="utf-8") as f:
        saved = json.load(f)
    value = next(p for p in saved["poses"] if p["key"] == "ɪ")["muscles"]["jaw_open"]["alpha0"]
    print("saved α0:", value)
    if len(repr(value)) > 10:
        fail("the slider's value is saved with float noise: %r" % value)
    print(m["widgets"]["Viewport/showing"]["value"], "- face:", m["state"]["face_source"])
    if m["state"]["face_source"] != "pose" or m["widgets"]["Viewport/showing"]["value"] != "Showing: pose ɪ":
        fail("the slider of pose ɪ left the viewport on %r" % m["widgets"]["Viewport/showing"]["value"])

    # A click on a slider keeps its value (no jump to the click); Ctrl+click types a value; the
    # range the slider was dragged on stays after the release (the handle stays put).
    r0 = "Inspector/pose/jaw_open/r0"
    def slider(m):
        return m["widgets"][r0]["value"]
    m = ed.fresh()
    v0, undo0 = slider(m)["value"], m["state"]["undo"]
    ed.click(r0, fx=0.92)
    m = ed.fresh()
    print("r0 %.4f, clicked at 92 %% of [%.3f, %.3f]: %.4f" %
          (v0, slider(m)["min"], slider(m)["max"], slider(m)["value"]))
    if slider(m)["value"] != v0 or m["state"]["undo"] != undo0:
        fail("a click on the slider changed r0 %r -> %r (undo %r)" %
             (v0, slider(m)["value"], m["state"]["undo"]))
    top = slider(m)["max"]
    x, y = ed.centre(r0)
    ed.move(x, y)
    ed.xdo("keydown", "ctrl")
    ed.xdo("mousedown", "1")
    time.sleep(0.2)
    ed.xdo("mouseup", "1")
    ed.xdo("keyup", "ctrl")
    ed.wait(lambda m: m["widgets"][r0]["active"], "Ctrl+click to type into r0")
    ed.key("ctrl+a", "BackSpace")
    ed.type("%g" % top)
    ed.key("Return")
    m = ed.wait(lambda m: abs(slider(m)["value"] - top) < 1e-6 and not m["widgets"][r0]["active"],
                "r0 typed at the end of its range")
    widened = (slider(m)["min"], slider(m)["max"])
    rx, ry, rw, rh = m["widgets"][r0]["rect"]
    ed.move(int(rx + rw * 0.5), int(ry + rh / 2))
    ed.xdo("mousedown", "1")
    time.sleep(0.25)
    for step in range(1, 7):
        ed.move(int(rx + rw * 0.5) - int(0.4 * rw) * step // 6, int(ry + rh / 2))
    m = ed.wait(lambda m: slider(m)["value"] < top - 1e-6, "r0 dragged")
    held = (slider(m)["min"], slider(m)["max"])
    ed.xdo("mouseup", "1")
    time.sleep(0.3)
    m = ed.fresh()
    after = (slider(m)["min"], slider(m)["max"])
    moved = top - slider(m)["value"]
    print("r0 typed %g: range %r; dragged 40 %% left: %.4f on %r, after the release %r" %
          (top, widened, slider(m)["value"], held, after))
    if after != held:
        fail("the slider's range changed on release: %r -> %r" % (held, after))
    if abs(moved - 0.4 * rw / (rw - 4) * (held[1] - held[0])) > 0.06 * (held[1] - held[0]):
        fail("the drag moved r0 by %.4f, not as far as the pointer (%r)" % (moved, held))

    ed.click("Timeline/Source")
    ed.click("Timeline/Source/letters")
    ed.wait(lambda m: m["state"]["source"] == "letters", "the letter rules")
    # A number the letters cannot speak is said so, at its line:column; the long message is
    # cut short of the frame time, not drawn over it.
    number = "42" * 20
    ed.type_into("Timeline/Text", "hi " + number, lambda m: m["state"]["text"])
    ed.key("Return")
    m = ed.wait(lambda m: "not spoken" in m["state"]["status"], "the unspoken number reported")
    status = m["state"]["status"]
    print("status:", status)
    if "1 number is not spoken" not in status or "1:4: byte 3: the number '4242" not in status:
        fail("the number is not reported with its place: %r" % status)
    st, ft = m["widgets"]["Status/status"]["rect"], m["widgets"]["Status/frame time"]["rect"]
    print("status line: message x %.0f-%.0f, frame time x %.0f-%.0f" %
          (st[0], st[0] + st[2], ft[0], ft[0] + ft[2]))
    if st[0] + st[2] > ft[0] or ft[0] + ft[2] > 1280:
        fail("the status message runs into the frame time: %r, %r" % (st, ft))
    ed.type_into("Timeline/Text", "hi, hi", lambda m: m["state"]["text"])
    ed.key("Return")
    m = ed.wait(lambda m: any("," in x["text"] for x in m["state"]["sounds"]) and
                not m["state"]["playing"], "the phrase with a comma")
    k = next(i for i, x in enumerate(m["state"]["sounds"]) if "," in x["text"])
    ed.drag("Timeline/end %d" % k, 20)
    m = ed.wait(lambda m: m["state"]["undo"].startswith("Retime"), "the pause's retime")
    print("undo:", m["state"]["undo"])
    if m["state"]["undo"] != "Retime the comma pause":
        fail("the pause's retime is named %r" % m["state"]["undo"])

    # A recorded pose is scrolled into view in the pose list (it is the list's last).
    ed.click("Timeline/Record face as…")
    ed.wait(lambda m: m["state"]["modal"] == "Record face", "the Record popup")
    ed.type_into("Record face/Letter", "zz", lambda m: m["widgets"]["Record face/Letter"]["value"])
    ed.key("Return")
    ed.wait(lambda m: m["state"]["selected_pose"] == "zz", "the face recorded as zz")
    shown = ed.until(lambda m: m["widgets"]["Library/Poses/pose list/zz"]["visible"],
                     "zz in view", timeout=5)
    if shown is None:
        fail("the recorded pose zz is not scrolled into view: %r" %
             ed.map["widgets"].get("Library/Poses/pose list/zz"))
    ed.key("ctrl+z")

    def places(m):
        return [m["widgets"]["Timeline/" + k]["rect"][0] for k in ("Loop", "Speed", "Blend")]
    ed.click("Timeline/Loop")
    m = ed.wait(lambda m: m["state"]["loop"] and not m["state"]["playing"], "Loop on, paused")
    paused = places(m)
    ed.click("Timeline/Play")
    m = ed.wait(lambda m: m["state"]["playing"], "playing")
    print("Loop, Speed, Blend at x", paused, "paused,", places(m), "playing")
    if places(m) != paused:
        fail("Loop, Speed and Blend moved when Play became Pause: %s -> %s" % (paused, places(m)))
    ed.click("Timeline/Play")
    ed.click("Timeline/Loop")
    ed.wait(lambda m: not m["state"]["playing"], "paused")
    time.sleep(4.5)  # most of the last 120 frames idle (waits of 0.05 s between them)
    m = ed.fresh()
    ft = m["state"]["frame_ms"]
    print("idle frame time:", ft)
    if ft["p50"] >= 45:
        fail("the idle editor's frame time counts its waits: %r" % ft)

for lang in ("en", "ru", "uk"):
    lib = os.path.join(work, lang + ".json")
    with open(lib, encoding="utf-8") as f:
        keys = [p["key"] for p in json.load(f)["poses"]]
    ed = Editor(os.environ["EDITOR_BIN"], [lib], work, env)
    m = ed.wait(lambda m: m["state"]["path"] == lib and
                all("Library/Poses/pose list/" + k in m["widgets"] for k in keys),
                "the pose list of " + lang)
    bad = missing(m)
    print("%s: %d keys, %d labels without glyphs" % (lang, len(keys), len(bad)))
    if bad:
        fail("%s: labels drawn with the fallback glyph: %s" % (lang, json.dumps(bad, ensure_ascii=False)[:600]))
    if lang == "en":
        tools(ed)
    ed.kill()
print("PASS")
PY
