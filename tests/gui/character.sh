#!/usr/bin/env bash
# The user's character in the real editor window under Xvfb (issue 20): the ICT FaceKit head
# fitted by the CLI, opened as `articula-editor CHAR.json`; the viewport shows the mesh (lit,
# skin-coloured), pose а opens its mouth (the mouth region differs from the rest pose's by
# pixels), the viseme strip shows the 15 Oculus visemes (a click shows one), placing a muscle
# picks on the mesh, Export writes the user's file with the Oculus
# visemes (the validator and three.js read it); after a crash the restored work shows the
# character again; Save writes the character file. Then the mesh is
# moved away between two runs: File > Open of the character asks where it is (saying it is
# missing), opens with
# the new place and saves it; the Parts tab changes a part's role (tinted by role) and Ctrl+Z
# restores it; the Landmarks step drags a landmark on the skin (undo, redo, saved and reopened);
# the Fit step shows the heat map, frames its worst region and refits from the confirmed steps;
# a changed mesh is named as changed, and File > New character
# from mesh… fits it in the editor (and a mesh that crashes Assimp is a message, not a crash).
set -euo pipefail
source "$(dirname "$0")/common.bash" "$@"
export VALIDATOR=${ARTICULA_GLTF_VALIDATOR:-$src/tools/gltf-validator/node_modules/gltf-validator}
cp "$src/tests/data/heads/ict-facekit/generic_neutral_mesh.obj" "$work/head.obj"
"$CLI_BIN" character fit "$work/head.obj" --library "$src/poses/ru.json" \
    -o "$work/head.char.json" >"$work/fit.txt"

drive <<'EOF'
import json, os, shutil, subprocess, time
from ui_driver import Editor, fail, pixel, is_skin

work = os.environ["WORK"]
char = os.path.join(work, "head.char.json")
shot = os.path.join(work, "shot.png")
ed = Editor(os.environ["EDITOR_BIN"], [char, "--screenshot", shot], work)
m = ed.wait(lambda m: m["state"]["character"] is not None, "the character open")
c = m["state"]["character"]
print("character:", c)
if not c["mesh"].endswith("head.obj") or c["vertices"] < 10000:
    fail("the character's mesh is not the ICT head: %s" % c)
if m["state"]["path"] != char:
    fail("the document is not the character file: " + m["state"]["path"])

def viewport_rect():
    return ed.widget("Viewport/viewport")["rect"]

def mouth_region(img):
    # The mouth: the middle third across, just below the viewport's middle (the head framed).
    x, y, w, h = viewport_rect()
    return [pixel(img, xx, yy) for yy in range(y + h // 2, y + 3 * h // 4, 2)
            for xx in range(x + w // 3, x + 2 * w // 3, 2)]

# The strip of thumbnails above the canvas first: the screenshots compare the same canvas.
ed.wait(lambda m: m["state"]["character"]["visemes"] == 15, "the viseme strip", timeout=90)
ed.click("Library/Poses/pose list/rest")
ed.wait(lambda m: m["state"]["selected_pose"] == "rest", "the rest pose shown")
rest = ed.screenshot(shot, keep_as=os.path.join(work, "rest.png"))
x, y, w, h = viewport_rect()
skin = sum(is_skin(pixel(rest, xx, yy)) for yy in range(y + h // 4, y + 3 * h // 4, 4)
           for xx in range(x + w // 3, x + 2 * w // 3, 4))
total = len(range(y + h // 4, y + 3 * h // 4, 4)) * len(range(x + w // 3, x + 2 * w // 3, 4))
print("rest: %.0f%% skin in the viewport's centre" % (100.0 * skin / total))
if skin < 0.3 * total:
    fail("the viewport does not show the character's skin")

posed_before = ed.state()["character"]["posed"]
ed.click("Library/Poses/pose list/а")
ed.wait(lambda m: m["state"]["selected_pose"] == "а" and m["state"]["character"]["posed"] > posed_before,
        "pose а on the character")
open_ = ed.screenshot(shot, keep_as=os.path.join(work, "a.png"))
a, b = mouth_region(rest), mouth_region(open_)
changed = sum(1 for p, q in zip(a, b) if max(abs(p[i] - q[i]) for i in range(3)) > 24)
print("mouth region: %d of %d pixels differ by more than 24 levels" % (changed, len(a)))
if changed < 0.02 * len(a):
    fail("pose а does not open the character's mouth")

# The viseme strip: 15 thumbnails of the character's mouth (waited for above); a click shows
# that viseme's pose.
m = ed.fresh()
pp = m["widgets"]["Viewport/visemes/viseme_PP"]
print("viseme_PP is pose", pp["value"])
if pp["value"] == m["state"]["selected_pose"]:
    fail("viseme_PP is the pose shown already: the click would prove nothing")
ed.click("Viewport/visemes/viseme_PP")
ed.wait(lambda m: m["state"]["selected_pose"] == pp["value"], "viseme_PP's pose shown")

# The Parts step: the Parts tab lists the mesh's parts with their roles and tints the viewport
# by role; one click changes a role through the undo stack, Ctrl+Z restores it.
ed.click("Library/Parts")
m = ed.wait(lambda m: m["state"]["character"]["tinted"], "the Parts step's tint")
roles = m["state"]["character"]["roles"]
print("roles:", roles)
if len(roles) != m["state"]["character"]["parts"] or "skin" not in roles:
    fail("the Parts step does not list every part with a role: %s" % roles)
k = roles.index("skin")
tinted = ed.screenshot(shot, keep_as=os.path.join(work, "parts.png"))
t = mouth_region(tinted)
if sum(1 for p, q in zip(a, t) if max(abs(p[i] - q[i]) for i in range(3)) > 24) < 0.2 * len(a):
    fail("the Parts step does not tint the character")
ed.click("Library/Parts/part %d/other" % k)
m = ed.wait(lambda m: m["state"]["character"]["roles"][k] == "other", "part %d made other" % k)
if not m["state"]["dirty"] or "role" not in m["state"]["undo"].lower():
    fail("the role change is not an undoable edit: %s" % m["state"]["undo"])
ed.move(5, 300)
ed.key("ctrl+z")
ed.wait(lambda m: m["state"]["character"]["roles"] == roles, "the role restored by undo")
ed.click("Library/Muscles")
ed.wait(lambda m: not m["state"]["character"]["tinted"], "the tint gone with the Parts step")

# The Landmarks step: the landmarks drawn over the mesh (ui-map points); one dragged with the
# mouse moves on the skin as one undo step (the seam traced again in it), Ctrl+Z puts it back,
# Ctrl+Shift+Z moves it again, and Save writes it into the character file.
ed.click("Library/Landmarks")
m = ed.wait(lambda m: m["state"]["character"]["landmarks_shown"] and
            "Viewport/landmark nose_tip" in m["widgets"], "the landmarks over the mesh")
before = m["state"]["character"]["landmarks"]
if before["seam"] < 3:
    fail("the character has no lip seam: %s" % before)
ed.drag("Viewport/landmark nose_tip", 14, 6)
m = ed.wait(lambda m: m["state"]["character"]["landmarks"]["nose_tip"] != before["nose_tip"]
            and not m["widgets"]["Viewport/landmark nose_tip"]["active"], "the dragged nose tip")
moved = m["state"]["character"]["landmarks"]["nose_tip"]
print("nose tip", before["nose_tip"], "->", moved, "undo:", m["state"]["undo"])
if m["state"]["undo"] != "Move landmark nose_tip":
    fail("the drag is not one undo step: " + m["state"]["undo"])
if abs(moved[0] - before["nose_tip"][0]) < 1e-3 * abs(before["crown"][1] - before["chin"][1]):
    fail("the drag to the side did not move the nose tip sideways")
ed.move(5, 300)
ed.key("ctrl+z")
m = ed.wait(lambda m: m["state"]["character"]["landmarks"]["nose_tip"] == before["nose_tip"],
            "the nose tip put back by undo")
if m["state"]["character"]["landmarks"] != before:
    fail("undo did not put every landmark and the seam back")
ed.key("ctrl+shift+z")
ed.wait(lambda m: m["state"]["character"]["landmarks"]["nose_tip"] == moved, "the move redone")
# Re-detect puts back what the fit found (one undo step: Ctrl+Z brings the moved one back).
ed.click("Library/Landmarks/Re-detect")
m = ed.wait(lambda m: m["state"]["character"]["landmarks"]["nose_tip"] != moved, "Re-detect")
found = m["state"]["character"]["landmarks"]["nose_tip"]
if max(abs(p - q) for p, q in zip(found, before["nose_tip"])) > 1e-6:
    fail("Re-detect did not find the nose tip the fit found: %s" % found)
ed.move(5, 300)
ed.key("ctrl+z")
ed.wait(lambda m: m["state"]["character"]["landmarks"]["nose_tip"] == moved, "Re-detect undone")
ed.key("ctrl+s")
ed.wait(lambda m: not m["state"]["dirty"], "the moved landmark saved")
with open(char, encoding="utf-8") as f:
    if json.load(f)["landmarks"]["nose_tip"] != moved:
        fail("Save did not write the moved landmark")
ed.click("Library/Poses")

# Place muscle picks on the character's mesh: a click on the cheek left of the mouth (the
# head's right side) puts the new muscle's centre there, (u, v) through the bind.
ed.click("Library/Muscles")
n0 = len(ed.state()["muscle_names"])
ed.click("Library/Muscles/Add")
m = ed.wait(lambda m: len(m["state"]["muscle_names"]) == n0 + 1 and m["state"]["tool"] == "place muscle",
            "a new muscle and the place tool")
start = m["state"]["selected_muscle_centre"]
ed.click("Viewport/viewport", fx=0.43, fy=0.64)
m = ed.wait(lambda m: m["state"]["selected_muscle_centre"] != start, "the click to place the centre")
placed = m["state"]["selected_muscle_centre"]
print("placed on the mesh at", placed, "undo:", m["state"]["undo"])
if not (placed[0] < 20 and 3 < placed[1] < 15):
    fail("the centre %s is not where the click on the mesh was (left of the midline, mouth height)"
         % placed)

# Export > Character with visemes…: the user's own file with the Oculus visemes, on a worker
# thread; the Khronos validator and three.js read it back (when ./test installed them).
out = os.path.join(work, "visemes.glb")
ed.click("Menu/Export")
ed.click("Menu/Export/Character with visemes…")
ed.wait(lambda m: m["state"]["modal"] == "file dialog", "the export dialog")
ed.type_into("file dialog/##path", out, lambda m: m["widgets"]["file dialog/##path"]["value"])
ed.click("file dialog/Export")
m = ed.wait(lambda m: m["state"]["modal"] != "file dialog" and m["state"]["jobs"] == 0,
            "the character export", timeout=120)
if m["state"]["modal"] == "Error":
    fail("the character export failed: " + m["state"]["error"])
print("status:", m["state"]["status"])
if not os.path.exists(out) or "15 morph targets" not in m["state"]["status"]:
    fail("the export did not write 15 morph targets: " + m["state"]["status"])
validator = os.environ["VALIDATOR"]
three = os.path.join(os.environ["SRC"], "tools", "three")
oculus = ["viseme_" + v for v in "sil PP FF TH DD kk CH SS nn RR aa E I O U".split()]
if os.path.exists(os.path.join(validator, "package.json")) and os.path.isdir(
        os.path.join(three, "node_modules", "three")):
    r = subprocess.run(["node", os.path.join(os.environ["SRC"], "tests/cli/character_validate.js"),
                        validator, out, "-"], capture_output=True, text=True)
    print(r.stdout.strip())
    if r.returncode != 0:
        fail("the validator rejects the editor's character export: " + r.stderr)
    r = subprocess.run(["node", os.path.join(os.environ["SRC"], "tests/cli/character_three.mjs"),
                        three, out, "defaultobject", "9409"] + oculus, capture_output=True, text=True)
    print(r.stdout.strip())
    if r.returncode != 0:
        fail("three.js does not read the editor's character export: " + r.stdout + r.stderr)
else:
    print("no glTF-Validator / three.js installed: the export is checked by its status only")

# A crash with the placed muscle unsaved: the next start offers the autosaved work, and Restore
# brings back the character too (its mesh under the restored library), so Save writes the
# character file, never a bare library over it.
recovery_dir = os.path.join(work, "state", "recovery")
deadline = time.time() + 30
while not (os.path.isdir(recovery_dir) and os.listdir(recovery_dir)) and time.time() < deadline:
    time.sleep(0.2)
if not os.listdir(recovery_dir):
    fail("no recovery file was autosaved")
ed.kill()
ed = Editor(os.environ["EDITOR_BIN"], ["--screenshot", shot], work)  # the heat map is looked at
ed.wait(lambda m: m["state"]["modal"] == "Recover unsaved work?", "the recovery offer")
ed.click("Recover unsaved work?/Restore")
m = ed.wait(lambda m: m["state"]["path"] == char and m["state"]["dirty"], "the restored work")
if m["state"]["character"] is None:
    fail("the restored work on a character does not show the character")
if len(m["state"]["muscle_names"]) != n0 + 1:
    fail("the restored work lacks the placed muscle")
if m["state"]["character"]["landmarks"]["nose_tip"] != moved:
    fail("the reopened character lost the moved landmark: %s" % m["state"]["character"]["landmarks"])

# Save: the character file, atomically, with the library; it opens again.
ed.move(5, 300)
ed.key("ctrl+s")
ed.wait(lambda m: not m["state"]["dirty"] and "Saved" in m["state"]["status"], "saved")
with open(char, encoding="utf-8") as f:
    saved = json.load(f)
if saved["format"] != "articula-character" or saved["mesh"]["path"] != "head.obj":
    fail("Save did not write the character file: %s" % saved.get("format"))
if len(saved["library"]["muscles"]) != n0 + 1:
    fail("the saved character's library lacks the placed muscle")

# The Fit step: the heat map of the fit's distances on the mesh, "Frame the worst region"
# points the camera at it, and Refit fits again from the parts and landmarks as left above
# (the moved nose tip), writing the character file again and reopening it.
ed.click("Library/Fit")
m = ed.wait(lambda m: m["state"]["character"]["heat_shown"], "the heat map")
heat = ed.screenshot(shot, keep_as=os.path.join(work, "heat.png"))
t = mouth_region(heat)
if sum(1 for p, q in zip(a, t) if max(abs(p[i] - q[i]) for i in range(3)) > 24) < 0.2 * len(a):
    fail("the Fit step does not show the heat map on the character")
before = m["state"]["camera"]["distance"], m["state"]["character"]["camera_target"]
ed.click("Library/Fit/Frame the worst region")
m = ed.wait(lambda m: "worst fit region" in m["state"]["status"], "the worst region framed")
print(m["state"]["status"], m["state"]["camera"], m["state"]["character"]["camera_target"])
# One measure: the heat map's worst distance is the Fit tab's max figure, also with the nose
# tip moved and saved since the fit (character/fit_distance.hpp).
worst = float(m["state"]["status"].split("(")[1].split(" %")[0])
if abs(worst - m["state"]["character"]["fit"]["max"]) > 0.006:
    fail("the heat map's worst %.2f %% is not the Fit tab's max %.2f %%" %
         (worst, m["state"]["character"]["fit"]["max"]))
if m["state"]["camera"]["distance"] >= before[0] or m["state"]["character"]["camera_target"] == before[1]:
    fail("Frame the worst region did not move the camera closer to it")
ed.click("Library/Fit/Refit")
m = ed.wait(lambda m: m["state"]["modal"] == "Error" or (m["state"]["jobs"] == 0 and
            m["state"]["status"].startswith("Refitted")), "the refit", timeout=120)
if m["state"]["modal"] == "Error":
    fail("the refit failed: " + m["state"]["error"])
print("refit:", m["state"]["status"])
c = m["state"]["character"]
if c is None or c["landmarks"]["nose_tip"] != moved or m["state"]["dirty"] or c["fit"]["mean"] <= 0:
    fail("the refit did not keep the confirmed landmarks or left no figures: %s" % c)
with open(char, encoding="utf-8") as f:
    refitted = json.load(f)
if refitted["landmarks"]["nose_tip"] != moved or len(refitted["library"]["muscles"]) != n0 + 1:
    fail("the refitted character file lacks the moved landmark or the library")
# The refit is one undo step: undone, the fit before it is back (the file holds the refit:
# unsaved); redone, the document is as saved again.
if m["state"]["undo"] != "Refit the character":
    fail("the refit is not an undo step: " + m["state"]["undo"])
refit_mean = c["fit"]["mean"]
ed.move(5, 300)
ed.key("ctrl+z")
m = ed.wait(lambda m: m["state"]["undo"] != "Refit the character", "the refit undone")
if not m["state"]["dirty"] or m["state"]["character"]["fit"]["mean"] == refit_mean:
    fail("undoing the refit did not bring the fit before it back: %s" % m["state"]["character"]["fit"])
ed.key("ctrl+shift+z")
m = ed.wait(lambda m: m["state"]["undo"] == "Refit the character", "the refit redone")
if m["state"]["dirty"] or m["state"]["character"]["fit"]["mean"] != refit_mean:
    fail("redoing the refit did not bring it back as saved")
ed.key("ctrl+q")
ed.wait_exit()

# The mesh moved away between two runs: the editor asks where it is.
os.makedirs(os.path.join(work, "meshes"))
moved = os.path.join(work, "meshes", "face.obj")
shutil.move(os.path.join(work, "head.obj"), moved)
# This time through File > Open….
ed = Editor(os.environ["EDITOR_BIN"], [], work)
ed.click("Menu/File")
ed.click("Menu/File/Open…")
ed.wait(lambda m: m["state"]["modal"] == "file dialog", "the open dialog")
ed.type_into("file dialog/##path", char, lambda m: m["widgets"]["file dialog/##path"]["value"])
ed.key("Return")
m = ed.wait(lambda m: m["state"]["modal"] == "Where is the character's mesh?", "the question")
message = m["widgets"]["Where is the character's mesh?/message"]["value"]
print("asked:", message)
if "missing" not in message or "head.obj" not in message:
    fail("the question does not say the mesh is missing: " + message)
if m["state"]["character"] is not None:
    fail("a character opened without its mesh")
ed.type_into("Where is the character's mesh?/Mesh file", moved,
             lambda m: m["widgets"]["Where is the character's mesh?/Mesh file"]["value"])
ed.click("Where is the character's mesh?/Open with this mesh")
m = ed.wait(lambda m: m["state"]["character"] is not None, "the character with the moved mesh")
if m["state"]["character"]["mesh"] != moved or not m["state"]["dirty"]:
    fail("the moved mesh is not used (or not to be saved): %s" % m["state"]["character"])
ed.key("ctrl+s")
ed.wait(lambda m: not m["state"]["dirty"], "saved with the new mesh path")
with open(char, encoding="utf-8") as f:
    if json.load(f)["mesh"]["path"] != "meshes/face.obj":
        fail("the new mesh path is not saved")
ed.key("ctrl+q")
ed.wait_exit()

# A changed mesh is named as changed, and a different file is refused.
with open(moved, "a", encoding="utf-8") as f:
    f.write("# edited\n")
ed = Editor(os.environ["EDITOR_BIN"], [char], work)
m = ed.wait(lambda m: m["state"]["modal"] == "Where is the character's mesh?", "the question")
message = m["widgets"]["Where is the character's mesh?/message"]["value"]
print("asked:", message)
if "was changed since the fit" not in message or "sha256" not in message:
    fail("the question does not say the mesh changed: " + message)
ed.click("Where is the character's mesh?/Open with this mesh")
m = ed.wait(lambda m: m["widgets"].get("Where is the character's mesh?/error"), "the refusal")
print("refused:", m["widgets"]["Where is the character's mesh?/error"]["value"])
ed.click("Where is the character's mesh?/Cancel")
m = ed.wait(lambda m: m["state"]["modal"] == "", "the question closed")
if m["state"]["character"] is not None:
    fail("a changed mesh was opened")
ed.key("ctrl+q")
ed.wait_exit()
# File > New character from mesh…: the changed mesh read, then fitted in the editor (the Fit
# step's Fit), on a worker thread with its steps as progress; the figures in the status line.
ed = Editor(os.environ["EDITOR_BIN"], [os.path.join(os.environ["SRC"], "poses", "ru.json")], work)
ed.wait(lambda m: m["state"]["path"].endswith("ru.json"), "the library")
ed.click("Menu/File")
ed.click("Menu/File/New character from mesh…")
ed.wait(lambda m: m["state"]["modal"] == "file dialog", "the mesh dialog")
ed.type_into("file dialog/##path", moved, lambda m: m["widgets"]["file dialog/##path"]["value"])
ed.key("Return")
m = ed.wait(lambda m: m["state"]["character"] is not None and m["state"]["modal"] == "",
            "the mesh read")
if m["state"]["character"]["fitted"]:
    fail("the new character was fitted before its parts and landmarks were confirmed")
for attempt in range(3):  # the tab bar may still be settling (the character's tabs just added)
    ed.click("Library/Fit")
    if ed.until(lambda m: m["state"]["character"]["step"] == "fit", "the Fit step", timeout=5):
        break
ed.click("Library/Fit/Fit")
m = ed.wait(lambda m: m["state"]["character"]["fitted"] and m["state"]["jobs"] == 0, "the fit",
            timeout=120)
print("fitted:", m["state"]["status"])
fitted = os.path.join(work, "meshes", "face.char.json")
if m["state"]["character"]["path"] != fitted or "fit mean" not in m["state"]["status"]:
    fail("the new character is not %s with its figures: %s" % (fitted, m["state"]["status"]))
with open(fitted, encoding="utf-8") as f:
    if json.load(f)["mesh"]["path"] != "face.obj":
        fail("the new character file does not name its mesh relative to itself")
# A mesh that crashes Debian's Assimp (fuzz/corpus/fuzz_assimp/dae_segv_97ee733e, less its
# first byte, which picks the format there): the fit's worker says so, naming the file, and
# the editor stays up (Assimp reads in a child process: character/assimp_mesh.hpp).
crash = os.path.join(work, "crash.dae")
with open(os.path.join(os.environ["SRC"], "fuzz", "corpus", "fuzz_assimp", "dae_segv_97ee733e"),
          "rb") as f, open(crash, "wb") as out:
    out.write(f.read()[1:])
ed.click("Menu/File")
ed.click("Menu/File/New character from mesh…")
ed.wait(lambda m: m["state"]["modal"] == "file dialog", "the mesh dialog")
ed.type_into("file dialog/##path", crash, lambda m: m["widgets"]["file dialog/##path"]["value"])
ed.key("Return")
m = ed.wait(lambda m: m["state"]["modal"] == "Error" and m["state"]["jobs"] == 0,
            "the fit's error", timeout=120)
print("refused:", m["state"]["error"].strip())
if crash + ": Assimp crashed reading it (signal 11, SIGSEGV)" not in m["state"]["error"]:
    fail("the crash inside Assimp is not said naming the file: " + m["state"]["error"])
ed.click("Error/OK")
ed.wait(lambda m: m["state"]["modal"] == "", "the error closed")
ed.key("ctrl+q")
ed.wait_exit()
print("ok")
EOF
