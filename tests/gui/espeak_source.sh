#!/usr/bin/env bash
# eSpeak NG in the real editor window under Xvfb: the Source combo next to Speak chooses
# espeak, Speak lays out eSpeak's phonemes, the timeline's segments say "phoneme → pose", the
# phoneme the map lacks is reported in the status line, the waveform of the voice is drawn
# under the segments, and with an audio device (OpenAL Soft's wave writer standing in for a
# sound card) the playhead follows the voice's clock. (What the device gets, and playback
# without one: sound_playback.sh.)
set -euo pipefail
source "$(dirname "$0")/common.bash" "$@"
# The test face with an eSpeak map for "мама мыла раму" but for the short schwa "@-".
python3 - "$src/tests/data/libraries/editor_face.json" "$work/lib.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["espeak"] = {"voice": "ru", "phonemes": {"m": "м", "m;": "м", "A": "а", "a#": "а", "y": "ы",
                                           "l": "л", "r": "р", "r;": "р", "u": "у"}}
json.dump(d, open(sys.argv[2], "w"), ensure_ascii=False)
PY
cat > "$work/alsoft.conf" <<CONF
[general]
drivers=wave
[wave]
file=$work/heard.wav
CONF

drive <<'PY'
import json, os, sys
from ui_driver import Editor, fail, pixel

work = os.environ["WORK"]
lib = os.path.join(work, "lib.json")

def speak_with_espeak(ed):
    ed.wait(lambda m: m["state"]["path"] == lib, "the library")
    if ed.state()["source"] != "letters":
        fail("a library without sound_source should start with letters")
    ed.click("Timeline/Source")
    ed.click("Timeline/Source/espeak")
    m = ed.wait(lambda m: m["state"]["source"] == "espeak" or "without eSpeak" in m["state"]["status"],
                "espeak chosen")
    if m["state"]["source"] != "espeak":
        print("SKIP: built without eSpeak NG")
        sys.exit(0)
    ed.type_into("Timeline/Text", "мама мыла раму", lambda m: m["state"]["text"])
    ed.key("Return")
    m = ed.wait(lambda m: any(s["phoneme"] for s in m["state"]["sounds"]), "eSpeak's phonemes")
    ed.move(*ed.centre("Viewport/viewport"))
    ed.key("space")  # Speak built the timeline; Space plays it
    return m

# ---- With a sound device.
shot = os.path.join(work, "shot.png")
ed = Editor(os.environ["EDITOR_BIN"], [lib, "--screenshot", shot], work,
            {"ALSOFT_CONF": os.path.join(work, "alsoft.conf"), "ALSOFT_DRIVERS": "wave"})
m = speak_with_espeak(ed)
st = m["state"]
if not st["audio"]["device"]:
    fail("the wave writer should be a device: %r" % st["audio"])
phonemes = [s["phoneme"] for s in st["sounds"] if s["kind"] == "letter"]
print("phonemes:", " ".join(phonemes))
if phonemes[:4] != ["m", "A", "m", "a#"]:
    fail("not eSpeak's phonemes of мама: %r" % phonemes)
if "phoneme" not in st["status"] or "no pose" not in st["status"]:
    fail("the unmapped @- is not reported in the status line: %r" % st["status"])
# The segments say phoneme -> pose where they are wide enough.
shown = [w["value"]["shown"] for k, w in m["widgets"].items()
         if k.startswith("Timeline/segment ") and w["value"]["phoneme"]]
print("segments show:", shown)
if "m → м" not in shown or "a# → а" not in shown:
    fail("the timeline does not label phonemes with their poses: %r" % shown)
if "Timeline/waveform" not in m["widgets"]:
    fail("no waveform under the timeline")
# Playing: the playhead on the sound's clock while the voice is heard.
m = ed.wait(lambda m: m["state"]["audio"]["clock"] == "sound", "the playhead on the sound's clock")
print("on the sound's clock at %.3f s of %.3f s" % (m["state"]["playhead"], m["state"]["duration"]))
m = ed.wait(lambda m: not m["state"]["playing"], "the end of the phrase")
if m["state"]["playhead"] != m["state"]["duration"]:
    fail("playback did not reach the end")
# Look at the timeline with its labels and waveform (ARTICULA_GUI_SHOTS: keep it there).
keep = os.environ.get("ARTICULA_GUI_SHOTS")
ed.screenshot(shot,
              os.path.join(keep, "espeak_timeline.png") if keep else None)
ed.key("ctrl+q")
ed.wait_exit()
print("ok")
PY
