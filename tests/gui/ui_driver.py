"""Drives the real articula-editor window under X (Xvfb) the way a user does: xdotool moves
the mouse, clicks, drags and types; the editor's --ui-map file says where each widget is
(by label or ID path) and what the editor's state is. Used by the tests/gui/*.sh scripts."""

import json
import os
import signal
import struct
import subprocess
import sys
import time
import zlib

TIMEOUT = float(os.environ.get("ARTICULA_GUI_TIMEOUT", "40"))


_editor_logs = []  # every started editor's log: shown when a test fails


def fail(message):
    print("FAIL: " + message, file=sys.stderr)
    for path in dict.fromkeys(_editor_logs):
        try:
            with open(path, encoding="utf-8", errors="replace") as f:
                tail = f.readlines()[-60:]
        except OSError:
            continue
        print("--- the last lines of %s:" % path, file=sys.stderr)
        sys.stderr.writelines(tail)
    sys.exit(1)


class Editor:
    def __init__(self, editor, args, workdir, env_extra=None):
        self.workdir = workdir
        self.ui_map = os.path.join(workdir, "ui.json")
        if os.path.exists(self.ui_map):
            os.remove(self.ui_map)
        env = dict(os.environ)
        env.update({"LANG": "C.UTF-8", "LC_ALL": "C.UTF-8",
                    "ARTICULA_STATE_DIR": os.path.join(workdir, "state"),
                    "ARTICULA_CONFIG_DIR": os.path.join(workdir, "config")})
        env.update(env_extra or {})
        self.log = open(os.path.join(workdir, "editor.log"), "ab")
        _editor_logs.append(self.log.name)
        self.proc = subprocess.Popen([editor, "--ui-map", self.ui_map] + args, env=env,
                                     stdout=self.log, stderr=self.log)
        self.map = None
        self.acted = 0  # the ui-map frame at the last input: later lookups wait for newer ones
        self.wait(lambda m: m is not None, "the first ui-map")
        self.wid = None
        deadline = time.time() + TIMEOUT
        while time.time() < deadline and not self.wid:
            out = subprocess.run(["xdotool", "search", "--pid", str(self.proc.pid)],
                                 capture_output=True, text=True).stdout.split()
            if not out:
                out = subprocess.run(["xdotool", "search", "--name", "articula"],
                                     capture_output=True, text=True).stdout.split()
            self.wid = out[-1] if out else None
            time.sleep(0.2)
        if not self.wid:
            fail("no editor window found")
        # No window manager: the window sits at 0,0 and keys go where the pointer is.
        self.xdo("mousemove", "--window", self.wid, "5", "5")

    # ---- the ui-map
    def read(self):
        try:
            with open(self.ui_map, encoding="utf-8") as f:
                return json.load(f)
        except (OSError, ValueError):
            return None

    def until(self, cond, what, timeout=TIMEOUT):
        """The first ui-map (a new frame's) for which cond holds, or None after timeout seconds."""
        deadline = time.time() + timeout
        frame = -1
        while time.time() < deadline:
            if self.proc.poll() is not None:
                fail("the editor exited (%s) while waiting for %s" % (self.proc.returncode, what))
            m = self.read()
            if m is not None and m.get("frame") != frame:
                frame = m.get("frame")
                self.map = m
                try:
                    if cond(m):
                        return m
                except (KeyError, IndexError, TypeError):
                    pass
            time.sleep(0.1)
        return None

    def wait(self, cond, what, timeout=TIMEOUT):
        m = self.until(cond, what, timeout)
        if m is None:
            state = self.map["state"] if self.map else None
            fail("timed out waiting for %s; last state: %s" % (what, json.dumps(state, ensure_ascii=False)[:3000]))
        return m

    def state(self):
        return self.map["state"]

    def fresh(self):
        """Waits for a ui-map written after now (so it shows the effect of what was just done)."""
        t = time.time()
        time.sleep(0.15)
        first = self.read()
        f0 = first["frame"] if first else -1
        return self.wait(lambda m: m["frame"] > f0 + 1, "a fresh ui-map")

    @staticmethod
    def find(m, key):
        """In ui-map m, a widget by exact ID path, or by shown label when that is unique among
        visible ones; None when there is none."""
        w = m["widgets"]
        if key in w and w[key]["visible"]:
            return w[key]
        hits = [v for k, v in w.items() if v["label"] == key and v["visible"]]
        return hits[0] if len(hits) == 1 else None

    def widget(self, key):
        # A map written two frames after the last input shows the layout that input left.
        m = self.wait(lambda m: m["frame"] >= self.acted + 2 and self.find(m, key) is not None,
                      "widget " + key)
        return self.find(m, key)

    def centre(self, key, fx=0.5, fy=0.5):
        x, y, w, h = self.widget(key)["rect"]
        return int(x + w * fx), int(y + h * fy)

    # ---- input
    def xdo(self, *args):
        subprocess.run(["xdotool"] + list(args), check=True)
        m = self.read()
        if m is not None:
            self.acted = m["frame"]

    def move(self, x, y):
        self.xdo("mousemove", "--window", self.wid, str(x), str(y))
        time.sleep(0.15)

    def click(self, key, fx=0.5, fy=0.5):
        x, y = self.centre(key, fx, fy)
        self.move(x, y)
        self.xdo("mousedown", "1")
        time.sleep(0.2)
        self.xdo("mouseup", "1")
        time.sleep(0.3)

    def drag(self, key, dx, dy=0, fx=0.5, fy=0.5, steps=6, button="1"):
        x, y = self.centre(key, fx, fy)
        self.move(x, y)
        self.xdo("mousedown", button)
        time.sleep(0.25)
        for k in range(1, steps + 1):
            self.move(x + dx * k // steps, y + dy * k // steps)
        time.sleep(0.25)
        self.xdo("mouseup", button)
        time.sleep(0.3)

    def wheel(self, key, notches, fx=0.5, fy=0.5, modifier=None, horizontal=False):
        """Turns the mouse wheel over widget `key`: notches > 0 up (or left), < 0 down (right),
        one X button press each (4/5, horizontal 6/7), with `modifier` ("shift") held."""
        x, y = self.centre(key, fx, fy)
        self.move(x, y)
        button = (6 if notches > 0 else 7) if horizontal else (4 if notches > 0 else 5)
        if modifier:
            self.xdo("keydown", modifier)
            time.sleep(0.15)
        for _ in range(abs(notches)):
            self.xdo("click", str(button))
            time.sleep(0.2)
        if modifier:
            time.sleep(0.15)
            self.xdo("keyup", modifier)
        time.sleep(0.3)

    def key(self, *keys):
        for k in keys:
            self.xdo("key", "--delay", "60", k)
            time.sleep(0.25)

    def type(self, text):
        # xdotool types a character with no key of its own by remapping a spare keycode, and X
        # translates the key when the editor reads it, once a frame: the next character must
        # not be remapped before then (PLATFORM.md §3: --delay 40 at 3 ms frames). So the
        # delay follows the editor's frame time (llvmpipe on a busy machine can take 100 ms+).
        # The floor covers a frame slower than the recent ones (another process taking the
        # cores): under such load 60 ms lost a letter of a 9-letter phrase three times running.
        frame = self.map["state"]["frame_ms"]["max"] if self.map else 100
        delay = int(min(1000, max(120, 3 * frame)))
        self.xdo("type", "--delay", str(delay), text)
        time.sleep(0.4)

    def type_into(self, key, text, value, attempts=5, accept=None):
        """Clicks the text field `key`, replaces its text with `text` typed from the keyboard
        and waits until value(ui-map) equals it. Each step waits until the editor shows it (the
        field holds the keyboard, then reads empty), so on slow frames (a busy machine, a
        sanitizer or valgrind build) the click, the clearing and the typing never land in one
        frame, where ImGui would take the characters before the select-all. xdotool
        occasionally loses a character whose keycode it remapped before X delivered it, so a
        mismatch is cleared and typed again, at most `attempts` times. Where the exact text
        does not matter (only its length, say), accept(got) decides instead of equality."""
        done = accept if accept else (lambda got: got == text)
        for attempt in range(attempts):
            self.click(key)
            frame_s = self.map["state"]["frame_ms"]["max"] / 1000.0
            if self.until(lambda m: self.find(m, key)["active"], key + " to take the keyboard",
                          max(2.0, 10 * frame_s)) is None:
                print("typing attempt %d: the click left %s without the keyboard, retrying"
                      % (attempt + 1, key), file=sys.stderr)
                continue
            self.key("ctrl+a", "BackSpace")
            if self.until(lambda m: value(m) == "", key + " to be cleared",
                          max(2.0, 10 * frame_s)) is None:
                print("typing attempt %d: %s kept %r, retrying" % (attempt + 1, key, value(self.map)),
                      file=sys.stderr)
                continue
            self.type(text)
            frame_s = self.map["state"]["frame_ms"]["max"] / 1000.0
            m = self.until(lambda m: done(value(m)), "the typed text", max(2.0, 10 * frame_s))
            if m is not None:
                return m
            print("typing attempt %d gave %r, retrying" % (attempt + 1, value(self.map)), file=sys.stderr)
        fail("could not type %r into %s (got %r)" % (text, key, value(self.map)))

    # ---- the end
    def screenshot(self, path, keep_as=None):
        """Asks the editor (SIGUSR1) to write its --screenshot PATH and reads it back; keep_as
        copies it."""
        if os.path.exists(path):
            os.remove(path)
        self.proc.send_signal(signal.SIGUSR1)
        deadline = time.time() + TIMEOUT
        while time.time() < deadline and not os.path.exists(path):
            time.sleep(0.1)
        time.sleep(0.3)
        if not os.path.exists(path):
            fail("no screenshot written to " + path)
        if keep_as:
            with open(path, "rb") as src, open(keep_as, "wb") as dst:
                dst.write(src.read())
        return read_png(path)

    def wait_exit(self, timeout=TIMEOUT):
        try:
            return self.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            fail("the editor did not quit")

    def kill(self):
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()


def read_png(path):
    """(width, height, rows of RGB bytes) of an 8-bit RGB or RGBA, non-interlaced PNG."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(path + " is not a PNG")
    pos, idat, width, height, ctype = 8, b"", 0, 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or ctype not in (2, 6) or interlace:
                fail("unsupported PNG layout in " + path)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    bpp = 3 if ctype == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line) if bpp == 3 else bytes(
            v for k, v in enumerate(line) if k % 4 != 3))
        prev = line
    return width, height, rows


def pixel(img, x, y):
    _, _, rows = img
    r = rows[y]
    return r[3 * x], r[3 * x + 1], r[3 * x + 2]


def is_skin(rgb):
    r, g, b = rgb
    return r > 120 and r > g + 15 and g > b and r - b > 40


def check_paused_redraw(ed, shot, work, duration):
    """Pauses playback (Space) and checks what partial redraw left: the window's viewport
    against a whole redraw (the net shown and hidden again, the playhead still), and the
    screen (the X server's copy, which only the damaged rectangles reach, grabbed by ffmpeg
    without the pointer) against the window's image."""
    ed.key("space")
    m = ed.wait(lambda m: not m["state"]["playing"], "the pause")
    at = m["state"]["playhead"]
    ed.fresh()
    before = ed.screenshot(shot)
    # What the screen shows (the X server's copy, which only the damaged rectangles reach) must be
    # the window's image too: ffmpeg grabs the screen (without the pointer).
    grab = os.path.join(work, "screen.png")
    subprocess.run(["ffmpeg", "-loglevel", "error", "-y", "-f", "x11grab", "-draw_mouse", "0",
                    "-video_size", "%dx%d" % (before[0], before[1]), "-i", os.environ["DISPLAY"],
                    "-frames:v", "1", grab], check=True)
    screen = read_png(grab)

    ed.click("Viewport/Net")
    ed.wait(lambda m: m["widgets"]["Viewport/Net"]["value"] is True, "the net shown")
    ed.click("Viewport/Net")
    ed.wait(lambda m: m["widgets"]["Viewport/Net"]["value"] is False, "the net hidden again")
    m = ed.fresh()
    if m["state"]["playhead"] != at:
        fail("the playhead moved: %r -> %r" % (at, m["state"]["playhead"]))
    after = ed.screenshot(shot)

    x, y, w, h = m["widgets"]["Viewport/viewport"]["rect"]
    def compare(a_img, b_img):
        off = far = skin = 0
        for yy in range(y, y + h):
            for xx in range(x, x + w):
                a, b = pixel(a_img, xx, yy), pixel(b_img, xx, yy)
                d = max(abs(a[c] - b[c]) for c in range(3))
                off += d > 2
                far += d > 24
                skin += a[0] > 150 and a[0] > a[2] + 40
        return off, far, skin
    off, far, skin = compare(before, after)
    print("paused at %.3f s of %.3f s: %d of %d viewport pixels differ, %d by more than 24 levels; "
          "%d skin pixels" % (at, duration, off, w * h, far, skin))
    if skin < 0.05 * w * h:
        fail("the viewport shows no face")
    if far > 0.0005 * w * h:
        fail("the playing viewport left %d pixels that a whole redraw draws differently" % far)
    off, far, _ = compare(before, screen)
    print("the screen's viewport after playing: %d pixels differ from the window's image" % off)
    if off:
        fail("the screen shows %d viewport pixels other than the window's image" % off)
