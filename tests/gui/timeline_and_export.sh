#!/usr/bin/env bash
# The timeline and the exports in the real editor window under Xvfb: speak with Enter, Space
# plays and pauses, the arrow steps one frame, dragging a segment's end retimes the letter
# (every occurrence, one undo step), the blend mode changes, the face at the playhead is
# recorded as a new letter, A/B compare swaps the shown pose; then the track (JSON and CSV),
# a PNG of the view and a video of the phrase are exported (in the editor's process, with a
# progress bar), and a long video's export is cancelled (no file left).
set -euo pipefail
source "$(dirname "$0")/common.bash" "$@"
cp "$src/tests/data/libraries/editor_face.json" "$work/lib.json"

drive <<'EOF'
import csv, json, os, subprocess, sys, time
from ui_driver import Editor, fail, read_png, pixel, is_skin

work = os.environ["WORK"]
lib = os.path.join(work, "lib.json")
ed = Editor(os.environ["EDITOR_BIN"], [lib], work)
ed.wait(lambda m: m["state"]["path"] == lib, "the library")

# Speak with Enter in the text field.
ed.type_into("Timeline/Text", "мама", lambda m: m["state"]["text"])
ed.key("Return")
m = ed.wait(lambda m: [s["text"] for s in m["state"]["sounds"]] == ["", "м", "а", "м", "а", ""],
            "the timeline of мама")
sounds = m["state"]["sounds"]

# Space plays and pauses (with the pointer over the viewport, not in a text field); Speak
# only built the timeline (Speak starts playback is off by default).
ed.move(*ed.centre("Viewport/viewport"))
ed.key("Home", "space")
ed.wait(lambda m: m["state"]["playing"], "Space to play")
ed.key("space")
m = ed.wait(lambda m: not m["state"]["playing"], "Space to pause")
ed.key("space")
ed.wait(lambda m: m["state"]["playing"], "Space to play again")
ed.key("space")
m = ed.wait(lambda m: not m["state"]["playing"], "Space to pause again")
t0 = m["state"]["playhead"]
ed.key("Home")
ed.wait(lambda m: m["state"]["playhead"] == 0.0, "Home")
ed.key("Right", "Right", "Right")
m = ed.wait(lambda m: abs(m["state"]["playhead"] - 0.1) < 1e-9, "three frames of 1/30 s")

# Drag the end of the first м to the right: both м get longer, in one undo step.
old = sounds[1]["end"] - sounds[1]["start"]
x, y, w, h = ed.widget("Timeline/timeline")["rect"]
ed.drag("Timeline/end 1", int(0.06 / m["state"]["duration"] * (w - 12)))
m = ed.wait(lambda m: m["state"]["undo"].startswith("Retime"), "the retiming")
s = m["state"]["sounds"]
new1, new3 = s[1]["end"] - s[1]["start"], s[3]["end"] - s[3]["start"]
print("м: %.3f s -> %.3f s (second м %.3f s)" % (old, new1, new3))
if not (new1 > old + 0.02 and abs(new1 - new3) < 1e-9):
    fail("the drag did not retime both м")
ed.move(*ed.centre("Viewport/viewport"))
ed.key("ctrl+z")
m = ed.wait(lambda m: abs(m["state"]["sounds"][1]["end"] - m["state"]["sounds"][1]["start"] - old) < 1e-9,
            "undo of the retiming")

# The blend mode.
ed.click("Timeline/Blend")
ed.click("Timeline/Blend/hold")
ed.wait(lambda m: m["state"]["blend"] == "hold", "the hold blend")

# Record the face in the middle of the first а as the new letter о.
seg = m["state"]["sounds"][2]
ed.click("Timeline/timeline", fx=0.5, fy=0.8)  # scrub somewhere first
ed.move(*ed.centre("Viewport/viewport"))
ed.key("Home")
for _ in range(int(round((seg["start"] + seg["end"]) / 2 * 30))):
    ed.key("Right")
m = ed.wait(lambda m: m["state"]["current_sound"] == 2, "the playhead in а")
ed.click("Timeline/Record face as…")
ed.wait(lambda m: m["state"]["modal"] == "Record face", "the record popup")
ed.type_into("Record face/Letter", "о", lambda m: m["widgets"]["Record face/Letter"]["value"])
ed.key("Return")
m = ed.wait(lambda m: m["state"]["selected_pose"] == "о", "the recorded pose")
rec = m["state"]["selected_pose_muscles"]
print("recorded о:", rec)
with open(lib, encoding="utf-8") as f:
    a = next(p for p in json.load(f)["poses"] if p["key"] == "а")["muscles"]
# In hold mode the face inside а is exactly а.
for name, act in a.items():
    for k in ("alpha0", "beta0", "r0"):
        if abs(rec.get(name, {}).get(k, 0.0) - act[k]) > 1e-9:
            fail("the recorded face is not а's in hold mode (%s %s)" % (name, k))

# A/B compare: pose а against м.
ed.click("Library/Poses/pose list/а")
ed.click("Library/Poses/compare/A/B")
ed.click("Library/Poses/compare/with")
ed.click("Library/Poses/compare/м")
m = ed.wait(lambda m: m["state"]["compare"] == {"mode": "ab", "with": "м"} and m["state"]["shown_pose"] == "а",
            "A/B against м")
ed.click("Viewport/AB")
ed.wait(lambda m: m["state"]["shown_pose"] == "м", "showing B")
ed.click("Viewport/AB")
ed.wait(lambda m: m["state"]["shown_pose"] == "а", "showing A again")
ed.click("Library/Poses/compare/Off")

def export(menu_item, path):
    ed.click("Menu/Export")
    ed.click("Menu/Export/" + menu_item)
    ed.wait(lambda m: m["state"]["modal"] == "file dialog", "the export dialog")
    ed.type_into("file dialog/##path", path, lambda m: m["widgets"]["file dialog/##path"]["value"])
    ed.key("Return")
    ed.wait(lambda m: m["state"]["modal"] == "", "the export to finish")

# Track JSON and CSV of the phrase, as `articula say` would write it.
track = os.path.join(work, "track.json")
export("Track (JSON)…", track)
with open(track, encoding="utf-8") as f:
    t = json.load(f)
if [s["text"] for s in t["sounds"]] != ["", "м", "а", "м", "а", ""] or t["blend"] != "hold":
    fail("the JSON track does not hold the phrase")
if len(t["frames"]) != int(t["duration"] * 30 + 1e-9) + 1:
    fail("the JSON track has %d frames for %.3f s" % (len(t["frames"]), t["duration"]))
table = os.path.join(work, "track.csv")
export("Track (CSV)…", table)
with open(table, encoding="utf-8") as f:
    rows = list(csv.reader(f))
if rows[0][:3] != ["t", "sound", "key"] or len(rows) != len(t["frames"]) + 1:
    fail("the CSV track is not the same track")

# PNG of the view.
png = os.path.join(work, "view.png")
export("PNG of the view…", png)
img = read_png(png)
w, h, _ = img
skin = sum(is_skin(pixel(img, xx, yy)) for yy in range(h // 4, 3 * h // 4, 6) for xx in range(w // 3, 2 * w // 3, 6))
total = len(range(h // 4, 3 * h // 4, 6)) * len(range(w // 3, 2 * w // 3, 6))
print("view.png %dx%d, %.0f%% skin in the centre" % (w, h, 100.0 * skin / total))
if skin < 0.3 * total:
    fail("the PNG of the view does not show the head")

# Video, rendered in the editor: the progress window counts frames, the file decodes.
video = os.path.join(work, "phrase.mp4")
export("Video of the phrase…", video)
m = ed.wait(lambda m: m["state"]["jobs"] == 1 and
            m["widgets"].get("Export video/progress", {}).get("value", {}).get("total", 0) > 0,
            "the progress window")
p = m["widgets"]["Export video/progress"]["value"]
print("progress:", p)
if p["total"] != len(t["frames"]):
    fail("the progress counts %d frames, the track has %d" % (p["total"], len(t["frames"])))
m = ed.wait(lambda m: m["state"]["jobs"] == 0, "the video render", timeout=300)
if m["state"]["modal"] == "Error":
    fail("the video export failed: " + m["state"]["error"])
probe = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                        "-show_entries", "stream=nb_read_frames,codec_name", "-of", "csv=p=0",
                        video], capture_output=True, text=True).stdout.strip()
print("video: %d bytes, %s" % (os.path.getsize(video), probe))
if probe != "h264,%d" % len(t["frames"]):
    fail("the video is '%s', expected %d H.264 frames" % (probe, len(t["frames"])))

# A long phrase's video, cancelled while it renders: no video, no temporary file.
# (Which letters arrive does not matter, only that the phrase is long: under load xdotool
# loses a character of a long Cyrillic string now and then.)
ed.type_into("Timeline/Text", "мама " * 16, lambda m: m["state"]["text"],
             accept=lambda got: len(got) >= 60)
ed.key("Return")
ed.wait(lambda m: m["state"]["duration"] > 8, "the long phrase")
long_video = os.path.join(work, "long.mp4")
export("Video of the phrase…", long_video)
m = ed.wait(lambda m: m["state"]["jobs"] == 1 and
            m["widgets"].get("Export video/progress", {}).get("value", {}).get("done", 0) > 0,
            "the long video to start")
ed.click("Export video/Cancel")
m = ed.wait(lambda m: m["state"]["jobs"] == 0, "the cancel")
print("cancelled:", m["state"]["status"])
if "Cancelled" not in m["state"]["status"]:
    fail("the status does not say the video was cancelled: " + m["state"]["status"])
left = [f for f in os.listdir(work) if f.startswith("long") or f.startswith(".long")]
if left:
    fail("a cancelled video left files: %s" % left)
ed.kill()
print("PASS")
EOF
