#!/usr/bin/env bash
# Files and never losing work, in the real editor window under Xvfb:
# - an invalid library (on the command line, or in the Open dialog) shows the engine's message
#   naming the file and the JSON pointer, and changes nothing; a failing Save As likewise;
# - while dirty the editor autosaves a recovery file; after a crash (kill -9) the next start
#   offers it, Restore brings the change back (unsaved), Save makes it clean and removes it;
# - recent files and the UI scale are remembered between runs;
# - a crash prints the signal, a backtrace and the recovery directory, and keeps its exit status.
set -euo pipefail
source "$(dirname "$0")/common.bash" "$@"
cp "$src/tests/data/libraries/editor_face.json" "$work/lib.json"
cp "$src/tests/data/libraries/broken/sigma_not_positive.json" "$work/broken.json"

drive <<'EOF'
import json, os, signal, sys, time
from ui_driver import Editor, fail

work = os.environ["WORK"]
lib = os.path.join(work, "lib.json")
broken = os.path.join(work, "broken.json")
recovery_dir = os.path.join(work, "state", "recovery")
def recovery_files():
    return os.listdir(recovery_dir) if os.path.isdir(recovery_dir) else []

# An invalid library on the command line: the error names the file and the JSON pointer.
ed = Editor(os.environ["EDITOR_BIN"], [broken], work)
m = ed.wait(lambda m: m["state"]["modal"] == "Error", "the error for an invalid library")
print("error:", m["state"]["error"].strip())
if "broken.json" not in m["state"]["error"] or "/sigma" not in m["state"]["error"]:
    fail("the message does not name the file and the pointer")
if m["state"]["path"] != "":
    fail("an invalid library was opened")
ed.click("Error/OK")
ed.wait(lambda m: m["state"]["modal"] == "", "the error closed")

# Open the good library, then try the broken one in the Open dialog.
ed.key("ctrl+o")
ed.wait(lambda m: m["state"]["modal"] == "file dialog", "the Open dialog")
ed.type_into("file dialog/##path", lib, lambda m: m["widgets"]["file dialog/##path"]["value"])
ed.key("Return")
ed.wait(lambda m: m["state"]["path"] == lib and m["state"]["modal"] == "", "opening lib.json")
ed.key("ctrl+o")
ed.wait(lambda m: m["state"]["modal"] == "file dialog", "the Open dialog again")
ed.type_into("file dialog/##path", broken, lambda m: m["widgets"]["file dialog/##path"]["value"])
ed.click("file dialog/Open")
m = ed.wait(lambda m: "/sigma" in m["state"]["file_dialog_error"], "the dialog to show the error")
if m["state"]["path"] != lib:
    fail("a failed open changed the document")
ed.click("file dialog/Cancel")
ed.wait(lambda m: m["state"]["modal"] == "", "the dialog closed")

# A change, then a Save As that cannot write: the message shows, nothing changes.
pose = "а"
ed.click("Library/Poses/pose list/" + pose)
ed.wait(lambda m: m["state"]["selected_pose"] == pose, "pose selected")
ed.drag("Inspector/pose/jaw/r0", 60, fx=0.5)
m = ed.wait(lambda m: m["state"]["dirty"] and m["state"]["undo"] != "", "an edit")
edited = m["state"]["selected_pose_muscles"]["jaw"]["r0"]
ed.key("ctrl+shift+s")
ed.wait(lambda m: m["state"]["modal"] == "file dialog", "Save As")
bad = os.path.join(work, "lib.json", "x.json")  # a directory that is a file (root ignores modes)
ed.type_into("file dialog/##path", bad, lambda m: m["widgets"]["file dialog/##path"]["value"])
ed.key("Return")
m = ed.wait(lambda m: "cannot write" in m["state"]["file_dialog_error"], "the write error")
print("save error:", m["state"]["file_dialog_error"])
if m["state"]["path"] != lib or not m["state"]["dirty"] or os.path.exists(bad):
    fail("a failed save changed something")
ed.click("file dialog/Cancel")

# Autosave while dirty, then crash.
deadline = time.time() + 30
while not recovery_files() and time.time() < deadline:
    time.sleep(0.2)
if not recovery_files():
    fail("no recovery file was autosaved")
print("autosaved:", recovery_files())
ed.kill()

# The next start offers the recovery file; Restore brings the edit back, unsaved.
ed = Editor(os.environ["EDITOR_BIN"], [], work)
m = ed.wait(lambda m: m["state"]["modal"] == "Recover unsaved work?", "the recovery offer")
ed.click("Recover unsaved work?/Restore")
m = ed.wait(lambda m: m["state"]["path"] == lib and m["state"]["dirty"], "the restored library")
ed.click("Library/Poses/pose list/" + pose)
m = ed.wait(lambda m: m["state"]["selected_pose"] == pose, "pose selected")
if abs(m["state"]["selected_pose_muscles"]["jaw"]["r0"] - edited) > 1e-6:
    fail("the restored library lacks the edit")
ed.move(5, 300)
ed.key("ctrl+s")
m = ed.wait(lambda m: not m["state"]["dirty"], "saving the restored library")
with open(lib, encoding="utf-8") as f:
    saved = json.load(f)
p = next(p for p in saved["poses"] if p["key"] == pose)
if abs(p["muscles"]["jaw"]["r0"] - edited) > 1e-6:
    fail("the saved file lacks the restored edit")
ed.wait(lambda m: not recovery_files(), "the recovery file to go after saving", timeout=10)

# UI scale, then a clean quit: settings remember it and the recent file.
ed.click("Menu/View")
ed.click("Menu/View/UI scale")
ed.click("Menu/View/UI scale/150%")
ed.wait(lambda m: m["state"]["scale"] == 1.5, "the UI scale")
ed.key("ctrl+q")
if ed.wait_exit() != 0:
    fail("the editor did not quit cleanly")
with open(os.path.join(work, "config", "editor.json"), encoding="utf-8") as f:
    settings = json.load(f)
print("settings:", {k: v for k, v in settings.items() if k != "imgui_layout"})
if recovery_files():
    fail("a recovery file is left after a clean quit")

ed = Editor(os.environ["EDITOR_BIN"], [], work)
m = ed.wait(lambda m: m["state"]["scale"] == 1.5 and m["state"]["modal"] == "", "the remembered scale")
ed.click("Menu/File")
ed.click("Menu/File/Open Recent")
ed.click("Menu/File/Open Recent/" + lib)
ed.wait(lambda m: m["state"]["path"] == lib, "opening the recent file")
ed.key("ctrl+q")
if ed.wait_exit() != 0:
    fail("the editor did not quit cleanly")

# A crash says what happened and where the unsaved work is, and still dies of its signal.
ed = Editor(os.environ["EDITOR_BIN"], [lib], work)
ed.proc.send_signal(signal.SIGSEGV)
if ed.wait_exit() != -signal.SIGSEGV:
    fail("a SIGSEGV did not end the editor with that signal")
with open(os.path.join(work, "editor.log"), encoding="utf-8", errors="replace") as f:
    report = f.read().rsplit("articula-editor crashed:", 1)
if len(report) != 2 or not report[1].startswith(" SEGV. Backtrace:") or "[0x" not in report[1] \
        or recovery_dir not in report[1]:
    fail("no crash report (signal, backtrace, recovery directory) on stderr")
print("crash report:", report[1].strip().splitlines()[0])
print("PASS")
EOF
