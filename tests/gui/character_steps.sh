#!/usr/bin/env bash
# Issue 20's script in the real editor window under Xvfb, with the ICT FaceKit head: File > New
# character from mesh… reads the mesh and shows its parts (tinted by role) and landmarks before
# any fit; the parts are accepted, one landmark dragged on the skin (one undo step), Fit runs on
# the worker thread (one undo step, the character file written); the jaw muscle of pose а is
# raised with its slider and the mouth region differs by pixels from the rest pose's; Export
# with the Oculus visemes is read back by the Khronos validator and three.js; the slider drag is
# undone, and undo and redo walk across the fit (the character unfitted and fitted again); Save,
# reopen, and the landmark is where it was left. Then a mesh whose landmarks cannot be found
# (the eyeballs named as skin: "no eyes above the nose") is rescued: the landmarks are placed
# by hand on the mesh, then fitted.
set -euo pipefail
source "$(dirname "$0")/common.bash" "$@"
export VALIDATOR=${ARTICULA_GLTF_VALIDATOR:-$src/tools/gltf-validator/node_modules/gltf-validator}
ict="$src/tests/data/heads/ict-facekit/generic_neutral_mesh.obj"
cp "$ict" "$work/head.obj"
# The rescue mesh: the ICT head with its eyes' parts named as skin, which hides the eye openings
# from the landmark finder; and the landmarks the CLI finds on the unchanged head (the places a
# user would drag them to: the same geometry).
sed -e 's/^usemtl M_Sclera\(.*\)/usemtl M_Skin_S\1/' -e 's/^usemtl M_Iris\(.*\)/usemtl M_Skin_I\1/' \
    -e 's/^usemtl M_Lacrimal.*/usemtl M_Skin_L/' -e 's/^usemtl M_EyeBlend/usemtl M_Skin_B/' \
    -e 's/^usemtl M_EyeOcclusion/usemtl M_Skin_O/' "$ict" >"$work/blind.obj"
"$CLI_BIN" character fit "$work/blind.obj" --library "$src/poses/ru.json" -o "$work/x.json" \
    >/dev/null 2>"$work/blind.err" && { echo "FAIL: the rescue mesh's landmarks are found"; exit 1; }
grep -q "no face found" "$work/blind.err" || { echo "FAIL: $(cat "$work/blind.err")"; exit 1; }
"$CLI_BIN" character fit "$ict" --library "$src/poses/ru.json" -o "$work/truth.json" >/dev/null

drive <<'EOF'
import json, os, subprocess
from ui_driver import Editor, fail, pixel

work = os.environ["WORK"]
src = os.environ["SRC"]
shot = os.path.join(work, "shot.png")
mesh = os.path.join(work, "head.obj")
char = os.path.join(work, "head.char.json")

def differ(a, b):
    return sum(1 for p, q in zip(a, b) if max(abs(p[i] - q[i]) for i in range(3)) > 24)

ed = Editor(os.environ["EDITOR_BIN"], [os.path.join(src, "poses", "ru.json"), "--screenshot", shot], work)
ed.wait(lambda m: m["state"]["path"].endswith("ru.json"), "the library")

def viewport_rect():
    return ed.widget("Viewport/viewport")["rect"]

def mouth_region(img):
    x, y, w, h = viewport_rect()
    return [pixel(img, xx, yy) for yy in range(y + h // 2, y + 3 * h // 4, 2)
            for xx in range(x + w // 3, x + 2 * w // 3, 2)]

def step(name):
    # The step's tab; clicked again if the tab bar was still settling (the tabs just added).
    for attempt in range(3):
        ed.click("Library/" + name)
        if ed.until(lambda m: m["state"]["character"]["step"] == name.lower(), "the step", timeout=5):
            return
    fail("the %s step does not open" % name)

def new_character(path):
    ed.click("Menu/File")
    ed.click("Menu/File/New character from mesh…")
    ed.wait(lambda m: m["state"]["modal"] == "file dialog", "the mesh dialog")
    ed.type_into("file dialog/##path", path, lambda m: m["widgets"]["file dialog/##path"]["value"])
    ed.key("Return")
    # Read on a worker thread; the frame after it lands opens the Parts step.
    return ed.wait(lambda m: m["state"]["character"] is not None and m["state"]["modal"] == "" and
                   m["state"]["character"]["step"] == "parts", "the mesh read, its Parts step open")

# 1. Parts, before any fit: the mesh is read, its parts listed with their roles and tinted.
m = new_character(mesh)
c = m["state"]["character"]
print("read:", m["state"]["status"])
if c["fitted"] or c["detect_error"] or m["state"]["path"] != char:
    fail("the new mesh is not an unfitted character with its landmarks found: %s" % c)
if not c["tinted"] or "skin" not in c["roles"] or len(c["roles"]) != c["parts"]:
    fail("the Parts step does not show every part with its role: %s" % c)
if os.path.exists(char):
    fail("the character file was written before the fit")
parts = ed.screenshot(shot, keep_as=os.path.join(work, "parts.png"))

# 2. Landmarks: accept the parts (the next step), drag one landmark on the skin.
step("Landmarks")
m = ed.wait(lambda m: m["state"]["character"]["landmarks_shown"] and
            "Viewport/landmark chin" in m["widgets"], "the landmarks over the mesh")
before = m["state"]["character"]["landmarks"]
if before["seam"] < 3:
    fail("no lip seam was found: %s" % before)
ed.screenshot(shot, keep_as=os.path.join(work, "landmarks.png"))
# Seen from the side, the landmarks of the far side are behind the head: not drawn.
ed.click("Menu/View")
ed.click("Menu/View/Side")
m = ed.wait(lambda m: abs(m["state"]["camera"]["yaw"]) > 1.0, "the side view")
m = ed.fresh()
shown = [n for n in ("eye_outer_left", "eye_outer_right", "mouth_corner_left", "mouth_corner_right")
         if m["widgets"].get("Viewport/landmark " + n, {}).get("visible")]
print("seen from the side:", shown)
if len(shown) != 2 or shown[0][-4:] != shown[1][-4:]:
    fail("the side view does not hide the far side's landmarks behind the head: %s" % shown)
ed.click("Menu/View")
ed.click("Menu/View/Front")
ed.wait(lambda m: abs(m["state"]["camera"]["yaw"]) < 1e-3 and "Viewport/landmark chin" in m["widgets"],
        "the front view")
ed.drag("Viewport/landmark chin", 3, -3)
m = ed.wait(lambda m: m["state"]["character"]["landmarks"]["chin"] != before["chin"]
            and not m["widgets"]["Viewport/landmark chin"]["active"], "the dragged chin")
moved = m["state"]["character"]["landmarks"]["chin"]
print("chin", before["chin"], "->", moved, "undo:", m["state"]["undo"])
if m["state"]["undo"] != "Move landmark chin":
    fail("the drag is not one undo step: " + m["state"]["undo"])

# 3. Fit, on the worker thread: one undo step, the character file written.
step("Fit")
ed.click("Library/Fit/Fit")
m = ed.wait(lambda m: m["state"]["modal"] == "Error" or (m["state"]["jobs"] == 0 and
            m["state"]["character"]["fitted"]), "the fit", timeout=120)
if m["state"]["modal"] == "Error":
    fail("the fit failed: " + m["state"]["error"])
print("fit:", m["state"]["status"])
c = m["state"]["character"]
if m["state"]["undo"] != "Fit the character" or m["state"]["dirty"] or c["fit"]["mean"] <= 0:
    fail("the fit is not one saved undo step with figures: %s %s" % (m["state"]["undo"], c))
with open(char, encoding="utf-8") as f:
    if json.load(f)["landmarks"]["chin"] != moved:
        fail("the fitted file lacks the dragged landmark")
fit_mean = c["fit"]["mean"]

# 4. Raise the jaw muscle of pose а with its slider; the mouth opens against the rest pose.
ed.wait(lambda m: m["state"]["character"]["visemes"] == 15, "the viseme strip", timeout=90)
ed.click("Library/Poses")
ed.click("Library/Poses/pose list/rest")
ed.wait(lambda m: m["state"]["selected_pose"] == "rest", "the rest pose")
rest = ed.screenshot(shot, keep_as=os.path.join(work, "rest.png"))
ed.click("Library/Poses/pose list/а")
m = ed.wait(lambda m: m["state"]["selected_pose"] == "а", "pose а")
jaw0 = m["state"]["selected_pose_muscles"]["jaw_open"]["beta0"]
posed = m["state"]["character"]["posed"]
ed.drag("Inspector/pose/jaw_open/β0", -40, fx=0.5)
m = ed.wait(lambda m: m["state"]["selected_pose_muscles"]["jaw_open"]["beta0"] < jaw0 - 0.1 and
            m["state"]["character"]["posed"] > posed,
            "the jaw raised")
jaw1 = m["state"]["selected_pose_muscles"]["jaw_open"]["beta0"]
print("jaw_open β0 of а:", jaw0, "->", jaw1, "undo:", m["state"]["undo"])
opened = ed.screenshot(shot, keep_as=os.path.join(work, "a.png"))
a, b = mouth_region(rest), mouth_region(opened)
print("mouth region: %d of %d pixels differ from the rest pose's" % (differ(a, b), len(a)))
if differ(a, b) < 0.03 * len(a):
    fail("the raised jaw of pose а does not open the character's mouth")

# 5. Export with the Oculus visemes; the validator and three.js read it back.
out = os.path.join(work, "visemes.glb")
ed.click("Menu/Export")
ed.click("Menu/Export/Character with visemes…")
ed.wait(lambda m: m["state"]["modal"] == "file dialog", "the export dialog")
ed.type_into("file dialog/##path", out, lambda m: m["widgets"]["file dialog/##path"]["value"])
ed.click("file dialog/Export")
m = ed.wait(lambda m: m["state"]["modal"] != "file dialog" and m["state"]["jobs"] == 0,
            "the character export", timeout=120)
if m["state"]["modal"] == "Error" or "15 morph targets" not in m["state"]["status"]:
    fail("the export did not write the 15 Oculus visemes: %s %s" % (m["state"]["status"], m["state"]["error"]))
validator = os.environ["VALIDATOR"]
three = os.path.join(src, "tools", "three")
oculus = ["viseme_" + v for v in "sil PP FF TH DD kk CH SS nn RR aa E I O U".split()]
if os.path.exists(os.path.join(validator, "package.json")) and os.path.isdir(
        os.path.join(three, "node_modules", "three")):
    r = subprocess.run(["node", os.path.join(src, "tests/cli/character_validate.js"), validator, out, "-"],
                       capture_output=True, text=True)
    print(r.stdout.strip())
    if r.returncode != 0:
        fail("the validator rejects the export: " + r.stderr)
    r = subprocess.run(["node", os.path.join(src, "tests/cli/character_three.mjs"), three, out,
                        "defaultobject", "9409"] + oculus, capture_output=True, text=True)
    print(r.stdout.strip())
    if r.returncode != 0:
        fail("three.js does not read the export: " + r.stdout + r.stderr)
else:
    print("no glTF-Validator / three.js installed: the export is checked by its status only")

# 6. Undo the drag (the slider's); undo and redo across the fit; Save, reopen.
ed.move(5, 300)
ed.key("ctrl+z")
m = ed.wait(lambda m: m["state"]["selected_pose_muscles"]["jaw_open"]["beta0"] == jaw0, "the slider drag undone")
if m["state"]["undo"] != "Fit the character":
    fail("the step before the slider drag is not the fit: " + m["state"]["undo"])
ed.key("ctrl+z")
m = ed.wait(lambda m: not m["state"]["character"]["fitted"], "the fit undone")
if m["state"]["character"]["landmarks"]["chin"] != moved or m["state"]["undo"] != "Move landmark chin":
    fail("undoing the fit lost the landmark step before it: %s" % m["state"]["undo"])
ed.key("ctrl+shift+z")
m = ed.wait(lambda m: m["state"]["character"]["fitted"], "the fit redone")
if abs(m["state"]["character"]["fit"]["mean"] - fit_mean) > 1e-9:
    fail("the redone fit has other figures")
ed.key("ctrl+s")
m = ed.wait(lambda m: not m["state"]["dirty"] and "Saved" in m["state"]["status"], "saved")
ed.key("ctrl+q")
ed.wait_exit()
with open(char, encoding="utf-8") as f:
    saved = json.load(f)
pose_a = [p for p in saved["library"]["poses"] if p["key"] == "а"][0]
if abs(pose_a["muscles"]["jaw_open"]["beta0"] - jaw0) > 1e-9:
    fail("the saved pose а keeps the undone slider drag")
ed = Editor(os.environ["EDITOR_BIN"], [char], work)
m = ed.wait(lambda m: m["state"]["character"] is not None, "the character reopened")
if m["state"]["character"]["landmarks"]["chin"] != moved or not m["state"]["character"]["fitted"]:
    fail("the reopened character's landmark is not where it was left: %s" % m["state"]["character"]["landmarks"])

# An unsaved landmark move is in the recovery file: after a crash, Restore brings it back.
ed.wait(lambda m: m["state"]["character"]["visemes"] == 15, "the viseme strip (the canvas below it)",
        timeout=90)
step("Landmarks")
ed.wait(lambda m: "Viewport/landmark nose_tip" in m["widgets"], "the landmarks")
nose = ed.state()["character"]["landmarks"]["nose_tip"]
ed.drag("Viewport/landmark nose_tip", 4, 0)
m = ed.wait(lambda m: m["state"]["character"]["landmarks"]["nose_tip"] != nose and
            not m["widgets"]["Viewport/landmark nose_tip"]["active"], "the nose tip moved")
unsaved = m["state"]["character"]["landmarks"]["nose_tip"]
recovery_dir = os.path.join(work, "state", "recovery")
def kept():
    for name in os.listdir(recovery_dir) if os.path.isdir(recovery_dir) else []:
        with open(os.path.join(recovery_dir, name), encoding="utf-8") as f:
            setup = json.load(f).get("character_setup")
        if setup and setup["landmarks"]["nose_tip"] == unsaved:
            return True
    return False
ed.wait(lambda m: kept(), "the moved landmark autosaved")
ed.kill()
ed = Editor(os.environ["EDITOR_BIN"], [], work)
ed.wait(lambda m: m["state"]["modal"] == "Recover unsaved work?", "the recovery offer")
ed.click("Recover unsaved work?/Restore")
m = ed.wait(lambda m: m["state"]["character"] is not None and m["state"]["dirty"], "the restored work")
print("restored:", m["state"]["status"])
if m["state"]["character"]["landmarks"]["nose_tip"] != unsaved:
    fail("the restored character lacks the unsaved landmark move")
ed.move(5, 300)
ed.key("ctrl+s")
ed.wait(lambda m: not m["state"]["dirty"], "saved")
ed.key("ctrl+q")
ed.wait_exit()

# 7. The rescue: a mesh whose landmarks are not found; the user places them on the mesh, fits.
with open(os.path.join(work, "truth.json"), encoding="utf-8") as f:
    truth = json.load(f)["landmarks"]
ed = Editor(os.environ["EDITOR_BIN"], [os.path.join(src, "poses", "ru.json")], work)
ed.wait(lambda m: m["state"]["path"].endswith("ru.json"), "the library")
m = new_character(os.path.join(work, "blind.obj"))
c = m["state"]["character"]
print("read:", m["state"]["status"])
if c["fitted"] or "no eyes" not in c["detect_error"]:
    fail("the rescue mesh's failed detection is not said: %s" % c)
step("Fit")
m = ed.wait(lambda m: "Library/Fit/detect error" in m["widgets"], "the Fit step's message")
if "no eyes" not in m["widgets"]["Library/Fit/detect error"]["value"]:
    fail("the Fit step does not say why the landmarks were not found")
step("Landmarks")
ed.wait(lambda m: "Viewport/landmark chin" in m["widgets"], "the guessed landmarks")
names = [k for k in truth if not k.startswith("seam")]

def screen_map(m):
    # Fit space (x, y) to screen, least squares over the landmarks shown (a front view).
    rows = []
    for n in names:
        w = m["widgets"].get("Viewport/landmark " + n)
        if w and w["visible"]:
            x, y, ww, hh = w["rect"]
            p = m["state"]["character"]["landmarks"][n]
            rows.append((p[0], p[1], x + ww / 2.0, y + hh / 2.0))
    def solve(k):
        # [a b c] with screen = a * X + b * Y + c.
        s = [[0.0] * 3 for _ in range(3)]
        t = [0.0] * 3
        for X, Y, *scr in rows:
            v = (X, Y, 1.0)
            for i in range(3):
                t[i] += v[i] * scr[k]
                for j in range(3):
                    s[i][j] += v[i] * v[j]
        for i in range(3):  # Gauss-Jordan
            piv = s[i][i]
            for j in range(3):
                s[i][j] /= piv
            t[i] /= piv
            for r in range(3):
                if r != i:
                    f = s[r][i]
                    for j in range(3):
                        s[r][j] -= f * s[i][j]
                    t[r] -= f * t[i]
        return t
    return solve(0), solve(1)

head = abs(truth["crown"][1] - truth["chin"][1])
for rnd in range(3):
    m = ed.fresh()
    mx, my = screen_map(m)
    worst = 0.0
    for n in names:
        p = m["state"]["character"]["landmarks"][n]
        q = truth[n]
        err = max(abs(p[0] - q[0]), abs(p[1] - q[1]))
        worst = max(worst, err / head)
        if err < 0.01 * head:
            continue
        dx = (mx[0] * (q[0] - p[0]) + mx[1] * (q[1] - p[1]))
        dy = (my[0] * (q[0] - p[0]) + my[1] * (q[1] - p[1]))
        if abs(dx) < 1 and abs(dy) < 1:
            continue
        ed.drag("Viewport/landmark " + n, int(round(dx)), int(round(dy)))
        ed.wait(lambda m: not m["widgets"]["Viewport/landmark " + n]["active"], "the drag of " + n)
    print("round %d: the worst landmark was %.1f %% of the head height off" % (rnd, 100 * worst))
m = ed.fresh()
c = m["state"]["character"]
print("placed:", {n: [round(v, 2) for v in c["landmarks"][n]] for n in names}, "seam", c["landmarks"]["seam"])
# Not fitted yet and unsaved: a crash keeps the placed landmarks (the recovery file names the
# mesh), and Restore makes the unfitted character again with them.
placed = c["landmarks"]
def kept_placed():
    for name in os.listdir(recovery_dir) if os.path.isdir(recovery_dir) else []:
        with open(os.path.join(recovery_dir, name), encoding="utf-8") as f:
            setup = json.load(f).get("character_setup")
        if setup and not setup["fitted"] and all(setup["landmarks"][n] == placed[n] for n in names):
            return True
    return False
ed.wait(lambda m: kept_placed(), "the placed landmarks autosaved")
ed.kill()
ed = Editor(os.environ["EDITOR_BIN"], [], work)
ed.wait(lambda m: m["state"]["modal"] == "Recover unsaved work?", "the recovery offer")
ed.click("Recover unsaved work?/Restore")
m = ed.wait(lambda m: m["state"]["character"] is not None, "the restored unfitted character")
print("restored:", m["state"]["status"])
c = m["state"]["character"]
if c["fitted"] or any(c["landmarks"][n] != placed[n] for n in names) or not m["state"]["dirty"]:
    fail("the restored unfitted character lacks the placed landmarks: %s" % c)
step("Fit")
# The fit's window shows its step and cancels: nothing changes.
ed.click("Library/Fit/Fit")
m = ed.wait(lambda m: "Fit/progress" in m["widgets"], "the fit's progress window")
print("fitting:", m["widgets"]["Fit/progress"]["value"])
ed.click("Fit/Cancel")
m = ed.wait(lambda m: m["state"]["jobs"] == 0, "the fit cancelled", timeout=60)
print("cancelled:", m["state"]["status"])
if m["state"]["character"]["fitted"] or "Cancelled" not in m["state"]["status"]:
    fail("Cancel did not stop the fit: %s" % m["state"]["status"])
ed.click("Library/Fit/Fit")
m = ed.wait(lambda m: m["state"]["modal"] == "Error" or (m["state"]["jobs"] == 0 and
            m["state"]["character"]["fitted"]), "the rescued fit", timeout=120)
if m["state"]["modal"] == "Error":
    fail("the hand-placed landmarks did not fit: " + m["state"]["error"])
print("rescued:", m["state"]["status"])
if not os.path.exists(os.path.join(work, "blind.char.json")) or m["state"]["character"]["fit"]["p95"] > 3.0:
    fail("the rescued character is not written with a usable fit: %s" % m["state"]["character"]["fit"])
ed.key("ctrl+q")
ed.wait_exit()
print("ok")
EOF
