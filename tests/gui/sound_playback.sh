#!/usr/bin/env bash
# Sound in the real editor window under Xvfb, with an aligned take of an eSpeak "recording":
# with an audio device (OpenAL Soft's wave writer standing in for a sound card) playing the
# take plays the recording (the writer's file holds the voice) and the playhead follows the
# sound's clock; scrubbing plays grains; without a device (no driver, as on a machine with no
# sound) the take plays silently on the frame clock to its end, the status line says so once
# and the device probe prints nothing on stderr.
set -euo pipefail
source "$(dirname "$0")/common.bash" "$@"
cp "$src/tests/data/libraries/editor_face.json" "$work/lib.json"
espeak-ng -v ru -s 120 -w "$work/line.wav" "мама мыла раму, мама мыла раму"
cat > "$work/alsoft.conf" <<CONF
[general]
drivers=wave
[wave]
file=$work/heard.wav
CONF

drive <<'PY'
import os, struct, sys, wave
from ui_driver import Editor, fail

work = os.environ["WORK"]
lib, wav = os.path.join(work, "lib.json"), os.path.join(work, "line.wav")

def aligned_take(ed):
    ed.wait(lambda m: m["state"]["path"] == lib, "the library")
    ed.type_into("Timeline/Text", "мама мыла раму, мама мыла раму", lambda m: m["state"]["text"])
    ed.click("Menu/File")
    ed.click("Menu/File/Open audio…")
    ed.wait(lambda m: m["state"]["modal"] == "file dialog", "the Open audio dialog")
    ed.type_into("file dialog/##path", wav, lambda m: m["widgets"]["file dialog/##path"]["value"])
    ed.key("Return")
    ed.wait(lambda m: m["state"]["take"] and m["state"]["modal"] == "", "the recording")
    ed.click("Menu/Playback")
    ed.click("Menu/Playback/Align")
    return ed.wait(lambda m: m["state"]["take"]["aligned"], "the alignment", timeout=60)

def quit_without_saving(ed):
    # The alignment is an unsaved edit of the take: quitting asks first.
    ed.key("ctrl+q")
    ed.wait(lambda m: m["state"]["modal"] == "Unsaved take", "the unsaved-take question")
    ed.click("Unsaved take/Don't save")
    ed.wait_exit()

def peak_of(path):
    """The largest |sample| (full scale 1) and the length of a WAV the wave writer made (its
    WAVE_FORMAT_EXTENSIBLE header, 16-bit PCM or 32-bit float, which Python's wave refuses)."""
    data = open(path, "rb").read()
    pos, fmt, samples = 12, None, b""
    while pos + 8 <= len(data):
        cid, size = data[pos:pos + 4], struct.unpack("<I", data[pos + 4:pos + 8])[0]
        body = data[pos + 8:pos + 8 + size]
        if cid == b"fmt ":
            tag, channels, rate = struct.unpack("<HHI", body[:8])
            bits = struct.unpack("<H", body[14:16])[0]
            if tag == 0xFFFE:
                tag = struct.unpack("<H", body[24:26])[0]
            fmt = (tag, channels, rate, bits)
        elif cid == b"data":
            samples = body
        pos += 8 + size + (size & 1)
    if not fmt:
        fail("no fmt chunk in " + path)
    tag, channels, rate, bits = fmt
    if tag == 3 and bits == 32:
        values = [abs(v) for v in struct.unpack("<%df" % (len(samples) // 4), samples)]
    elif tag == 1 and bits == 16:
        values = [abs(v) / 32768 for v in struct.unpack("<%dh" % (len(samples) // 2), samples)]
    elif tag == 1 and bits == 8:
        values = [abs(v - 128) / 128 for v in samples]
    else:
        fail("an unexpected WAV format %r" % (fmt,))
    return (max(values) if values else 0.0), len(values) / channels / rate

# ---- With a device.
ed = Editor(os.environ["EDITOR_BIN"], [lib], work,
            {"ALSOFT_CONF": os.path.join(work, "alsoft.conf"), "ALSOFT_DRIVERS": "wave"})
m = aligned_take(ed)
if not m["state"]["audio"]["device"]:
    fail("the wave writer should be a device: %r" % m["state"]["audio"])
if not m["state"]["audio"]["has_sound"]:
    fail("the aligned take has no sound")
print("device:", m["state"]["audio"]["description"])
ed.move(*ed.centre("Viewport/viewport"))
ed.key("Home", "space")
m = ed.wait(lambda m: m["state"]["playing"] and m["state"]["audio"]["clock"] == "sound",
            "the playhead on the sound's clock")
print("on the sound's clock at %.3f s of %.3f s" % (m["state"]["playhead"], m["state"]["duration"]))
# While it plays, llvmpipe draws on the editor's own thread: with worker threads it frees fences
# they are still signalling (engine/render/include/articula/render/software_rasterizer.hpp).
task = "/proc/%d/task" % ed.proc.pid
threads = []
for t in os.listdir(task):
    try:
        with open(os.path.join(task, t, "comm")) as f:
            threads.append(f.read().strip())
    except OSError:  # a thread that ended meanwhile
        pass
if any(t.startswith("llvmpipe") for t in threads):
    fail("the editor runs llvmpipe's rasterizer threads: %r" % threads)
m = ed.wait(lambda m: not m["state"]["playing"], "the end of the take")
if m["state"]["playhead"] != m["state"]["duration"]:
    fail("playback did not reach the end")
if m["state"]["audio"]["sounding"]:
    fail("the sound did not stop with the timeline")
print("waveform draw: %.3f ms" % m["state"]["audio"]["waveform_draw_ms"])
quit_without_saving(ed)
peak, seconds = peak_of(os.path.join(work, "heard.wav"))
print("heard.wav: %.2f s, peak %.3f" % (seconds, peak))
if peak < 0.05:
    fail("the device got no voice (peak %.3f)" % peak)

# ---- Without a device: silent, on the frame clock, said once, nothing on stderr.
os.remove(os.path.join(work, "ui.json"))
open(os.path.join(work, "editor.log"), "w").close()
ed = Editor(os.environ["EDITOR_BIN"], [lib], work, {"ALSOFT_DRIVERS": "no-such-driver"})
m = aligned_take(ed)
if m["state"]["audio"]["device"]:
    fail("no driver should mean no device")
ed.move(*ed.centre("Viewport/viewport"))
ed.key("Home", "space")
m = ed.wait(lambda m: "No audio device" in m["state"]["status"], "the no-device notice")
m = ed.wait(lambda m: not m["state"]["playing"], "the end of the take, silently")
if m["state"]["playhead"] != m["state"]["duration"] or m["state"]["audio"]["clock"] != "frame":
    fail("without a device the frame clock should run to the end")
ed.click("Menu/Help")
ed.click("Menu/Help/Keys and actions…")
m = ed.wait(lambda m: "Help/sound" in m["widgets"], "the Help window")
if "no audio device" not in m["widgets"]["Help/sound"]["value"]:
    fail("Help does not say there is no sound: %r" % m["widgets"]["Help/sound"]["value"])
quit_without_saving(ed)
log = open(os.path.join(work, "editor.log"), encoding="utf-8", errors="replace").read()
if "ALSA lib" in log or "AL lib" in log:
    fail("the device probe printed on stderr:\n" + log)
print("ok")
PY
