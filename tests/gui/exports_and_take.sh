#!/usr/bin/env bash
# A day of dialogue work in one editor session (issue 22), in the real window under Xvfb:
# - exports never default to the library's path (LIB-track.json, LIB-cues.json next to it,
#   then the last export folder); an export onto the open library or the take's recording is
#   refused with a message and leaves the file alone; an export onto an existing file asks
#   (Cancel keeps the file, Replace writes it);
# - with an aligned take open every export follows the take: the track's and the cue file's
#   length are the recording's, the cue file names the recording (soundFile), the glTF
#   animation ends with the recording, and the video lasts as long and carries its sound;
# - Align reads the text field as it is now; the text edited after an align offers to
#   re-align (one undo step);
# - a phoneme boundary is grabbed 5 px beside it (a 6 px margin each side);
# - take edits are autosaved: after a crash (kill -9) the next start offers the take back
#   (aligned as it was, unsaved);
# - Quit with an unsaved library and an unsaved take, Don't save to both: autosave writes
#   nothing while the take's question waits, and the clean quit leaves no recovery file.
set -euo pipefail
source "$(dirname "$0")/common.bash" "$@"
cp "$src/poses/en.json" "$work/en.json"
mkdir -p "$work/out"
# The "recording": eSpeak reading the line slowly, so its length is not eSpeak's synthesis at
# the library's rate (what the exports followed before).
espeak-ng -v en -s 110 -w "$work/line.wav" "hello world"

drive <<'PY'
import hashlib, json, os, subprocess, time
from ui_driver import Editor, fail

work = os.environ["WORK"]
lib, wav = os.path.join(work, "en.json"), os.path.join(work, "line.wav")
out = os.path.join(work, "out")
env = {"ALSOFT_DRIVERS": "no-such-driver"}  # silent: the test is about files

def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()

lib_digest = digest(lib)
ed = Editor(os.environ["EDITOR_BIN"], [lib], work, env)
ed.wait(lambda m: m["state"]["path"] == lib, "the library")
ed.type_into("Timeline/Text", "hello world", lambda m: m["state"]["text"])
ed.key("Return")
ed.wait(lambda m: m["state"]["duration"] > 0.5, "the phrase spoken")

def path_field(m):
    return m["widgets"]["file dialog/##path"]["value"]

def open_export(item):
    ed.click("Menu/Export")
    ed.click("Menu/Export/" + item)
    return ed.wait(lambda m: m["state"]["modal"] == "file dialog", "the " + item + " dialog")

def type_path(path):
    ed.type_into("file dialog/##path", path, path_field)
    ed.key("Return")

# 1. The defaults are derived names next to the library, never the library.
m = open_export("Track (JSON)…")
if path_field(m) != os.path.join(work, "en-track.json"):
    fail("Export track proposes %r" % path_field(m))
# The open library is refused, with a message, and left as it was.
type_path(lib)
m = ed.wait(lambda m: "open library" in m["widgets"]["file dialog/error"]["value"],
            "the refusal to write over the library")
print("refused:", m["widgets"]["file dialog/error"]["value"])
if digest(lib) != lib_digest or m["state"]["dirty"]:
    fail("the export touched the library")
type_path(os.path.join(out, "first-track.json"))
ed.wait(lambda m: m["state"]["modal"] == "", "the track export")
if not os.path.exists(os.path.join(out, "first-track.json")):
    fail("no track written")

# The next export proposes the last export folder; the cue dialog's buttons are inside it.
m = open_export("Cues: Rhubarb JSON…")
wx, wy, ww, wh = m["widgets"]["file dialog/window"]["rect"]
for b in ("Export", "Cancel"):
    bx, by, bw, bh = ed.widget("file dialog/" + b)["rect"]
    if by + bh > wy + wh - 2:
        fail("the cue dialog's %s button (%r) is clipped by the dialog (%r)" %
             (b, [bx, by, bw, bh], [wx, wy, ww, wh]))
if path_field(m) != os.path.join(out, "en-cues.json"):
    fail("Export cues proposes %r, not the last export folder" % path_field(m))
ed.key("Return")
ed.wait(lambda m: m["state"]["modal"] == "", "the cue export")
cues = os.path.join(out, "en-cues.json")
before = digest(cues)

# An existing file: asked; Cancel keeps it, Replace writes it.
open_export("Cues: Rhubarb JSON…")
ed.key("Return")
ed.wait(lambda m: m["state"]["modal"] == "Replace file", "the Replace question")
ed.click("Replace file?/Cancel")
m = ed.wait(lambda m: m["state"]["modal"] == "file dialog", "back in the dialog")
ed.key("Escape")
ed.wait(lambda m: m["state"]["modal"] == "", "the dialog closed")
if digest(cues) != before:
    fail("Cancel replaced the file")

# 2. An aligned take: every export follows it. The audio is opened with "hello" in the
# field and the rest typed afterwards: Align reads the field as it is now.
ed.type_into("Timeline/Text", "hello", lambda m: m["state"]["text"])
ed.click("Menu/File")
ed.click("Menu/File/Open audio…")
ed.wait(lambda m: m["state"]["modal"] == "file dialog", "the Open audio dialog")
type_path(wav)
ed.wait(lambda m: m["state"]["take"] and m["state"]["modal"] == "", "the recording as a take")
ed.type_into("Timeline/Text", "hello world", lambda m: m["state"]["text"])
ed.click("Menu/Playback")
ed.click("Menu/Playback/Align")
m = ed.wait(lambda m: m["state"]["take"]["aligned"], "the alignment", timeout=60)
take = m["state"]["take"]
print("aligned %r: %d words; undo %r" % (take["transcript"], len(take["words"]), m["state"]["undo"]))
if take["transcript"] != "hello world" or len(take["words"]) != 2:
    fail("Align did not read the text field as it is now: %r" % take["transcript"])
if m["state"]["undo"] != "Align":
    fail("the first Align's undo step reads %r" % m["state"]["undo"])
seconds = m["state"]["take"]["seconds"]
print("take: %.3f s, timeline %.3f s" % (seconds, m["state"]["duration"]))

# The take's recording is refused as an export target.
open_export("Track (JSON)…")
type_path(wav)
m = ed.wait(lambda m: "recording" in m["widgets"]["file dialog/error"]["value"],
            "the refusal to write over the recording")
print("refused:", m["widgets"]["file dialog/error"]["value"])
type_path(os.path.join(out, "take-track.json"))
ed.wait(lambda m: m["state"]["modal"] == "", "the take's track")
with open(os.path.join(out, "take-track.json"), encoding="utf-8") as f:
    frames = json.load(f)["frames"]
print("track: %d frames, last at %.3f s" % (len(frames), frames[-1]["t"]))
if abs(frames[-1]["t"] - seconds) > 1 / 30 + 1e-6:
    fail("the track ends at %.3f s, the take at %.3f s" % (frames[-1]["t"], seconds))

# Replace, answered: the cue file is the take's, naming its recording.
open_export("Cues: Rhubarb JSON…")
ed.key("Return")
ed.wait(lambda m: m["state"]["modal"] == "Replace file", "the Replace question")
ed.click("Replace file?/Replace")
ed.wait(lambda m: m["state"]["modal"] == "", "the replacing export")
with open(cues, encoding="utf-8") as f:
    doc = json.load(f)
print("cues: %s, %.3f s, %d cues" % (doc["metadata"]["soundFile"], doc["metadata"]["duration"],
                                      len(doc["mouthCues"])))
if doc["metadata"]["soundFile"] != wav or abs(doc["metadata"]["duration"] - seconds) > 0.01:
    fail("the cue file does not follow the take: %r" % doc["metadata"])

# glTF (JSON): the animation ends with the recording.
gltf = os.path.join(out, "take.gltf")
open_export("glTF of the phrase…")
ed.click("file dialog/gltf (JSON)")
type_path(gltf)
m = ed.wait(lambda m: m["state"]["modal"] in ("", "Error") and m["state"]["jobs"] == 0,
            "the glTF export", timeout=120)
if m["state"]["modal"] == "Error":
    fail("the glTF export failed: " + m["state"]["error"])
with open(gltf, encoding="utf-8") as f:
    g = json.load(f)
end = g["accessors"][g["animations"][0]["samplers"][0]["input"]]["max"][0]
print("glTF animation ends at %.3f s" % end)
if abs(end - seconds) > 0.01:
    fail("the glTF animation ends at %.3f s, the take at %.3f s" % (end, seconds))

# The video: the take's length, with its recording as the sound.
video = os.path.join(out, "take.mp4")
open_export("Video of the phrase…")
type_path(video)
m = ed.wait(lambda m: m["state"]["jobs"] == 0 and m["state"]["modal"] in ("", "Error"),
            "the video render", timeout=300)
if m["state"]["modal"] == "Error":
    fail("the video export failed: " + m["state"]["error"])
print("status:", m["state"]["status"])
probe = subprocess.run(["ffprobe", "-v", "error", "-show_entries", "stream=codec_type,duration",
                        "-of", "json", video], capture_output=True, text=True).stdout
streams = json.loads(probe)["streams"]
print("video streams:", streams)
kinds = {s["codec_type"]: float(s["duration"]) for s in streams}
if "audio" not in kinds:
    fail("the take's video has no sound")
if abs(kinds["video"] - seconds) > 0.1 or abs(kinds["audio"] - seconds) > 0.1:
    fail("the take's video lasts %r, the take %.3f s" % (kinds, seconds))
if digest(lib) != lib_digest:
    fail("the library changed")

# 8. A boundary grabbed 5 px to its right (the 6 px margin): dragged, one fix recorded.
m = ed.fresh()
bounds = sorted((w["rect"][0] + w["rect"][2] / 2.0, k) for k, w in m["widgets"].items()
                if k.startswith("Timeline/boundary "))
gaps = [(min(bounds[i][0] - bounds[i - 1][0], bounds[i + 1][0] - bounds[i][0]), bounds[i][1])
        for i in range(1, len(bounds) - 1)]
gap, key = max(gaps)
x, y, w, h = m["widgets"][key]["rect"]
print("boundary %s, %.0f px from its neighbours" % (key, gap))
if gap < 14:
    fail("no boundary stands apart enough to test the grab margin: %r" % bounds)
ed.drag(key, 12, fx=(w / 2.0 + 5) / w, fy=0.7)
m = ed.wait(lambda m: m["state"]["take"]["corrections"] == 1, "the boundary grabbed 5 px beside it")

# 4. The transcript edited after the align: an offer to re-align, one undo step.
ed.type_into("Timeline/Text", "hello", lambda m: m["state"]["text"])
ed.click("Timeline/realign offer")
m = ed.wait(lambda m: m["state"]["take"]["transcript"] == "hello", "the re-align of the edit",
            timeout=60)
print("re-aligned %r: %d words; undo %r" % (m["state"]["take"]["transcript"],
                                            len(m["state"]["take"]["words"]), m["state"]["undo"]))
if len(m["state"]["take"]["words"]) != 1 or m["state"]["undo"] != "Align the edited transcript":
    fail("the edited transcript's re-align: %r" % m["state"]["take"])

# 7. The take's edits are autosaved: a crash, and the next start offers them back.
recovery = os.path.join(work, "state", "recovery")
takes = os.path.join(recovery, "takes")
def recovery_files():
    found = [f for f in os.listdir(recovery) if f != "takes"] if os.path.isdir(recovery) else []
    return found + (os.listdir(takes) if os.path.isdir(takes) else [])
ed.fresh()
time.sleep(3.5)  # longer than autosave's period
if not (os.path.isdir(takes) and os.listdir(takes)):
    fail("the unsaved take was not autosaved")
ed.kill()  # SIGKILL: a crash
ed = Editor(os.environ["EDITOR_BIN"], [lib], work, env)
ed.wait(lambda m: m["state"]["modal"] == "Recover unsaved take", "the offer of the take")
ed.click("Recover unsaved take?/Restore")
m = ed.wait(lambda m: m["state"]["take"] and m["state"]["modal"] == "", "the restored take")
t = m["state"]["take"]
print("restored take: %r, aligned %s, %d words, dirty %s" % (t["transcript"], t["aligned"],
                                                           len(t["words"]), t["dirty"]))
if t["transcript"] != "hello" or not t["aligned"] or len(t["words"]) != 1 or not t["dirty"]:
    fail("the restored take is not the one autosaved: %r" % t)

# Quit, Don't save to the library and to the take: no recovery file, then or after.
ed.drag("Inspector/pose/jaw_open/β0", 30)
ed.wait(lambda m: m["state"]["dirty"] and m["state"]["take"]["dirty"], "both documents unsaved")
ed.key("ctrl+q")
ed.wait(lambda m: m["state"]["modal"] == "Unsaved changes", "the library's question")
ed.click("Unsaved changes/Don't save")
ed.wait(lambda m: m["state"]["modal"] == "Unsaved take", "the take's question")
ed.fresh()
time.sleep(3.5)  # longer than autosave's period (AutosaveState::kSeconds)
library_files = [f for f in recovery_files() if not f.endswith(".take.json")]
if library_files:  # (the take's own, unanswered yet, may be there)
    fail("autosave wrote %s after Don't save" % library_files)
ed.click("Unsaved take/Don't save")
ed.wait_exit()
if recovery_files():
    fail("a clean quit left %s" % recovery_files())
print("PASS")
PY
