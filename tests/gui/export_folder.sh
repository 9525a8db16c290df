#!/usr/bin/env bash
# The export dialog opens where the last *successful* export went (this session): a refused
# or failed export does not move it (the folder used to be remembered before the export ran).
# A video refused for its extension in out/, then a PNG written to out/: only after the PNG do
# the export dialogs open in out/; a failed glTF export (into a folder that does not
# exist) leaves them there.
set -euo pipefail
source "$(dirname "$0")/common.bash" "$@"
cp "$src/tests/data/libraries/editor_face.json" "$work/lib.json"
mkdir -p "$work/out"

drive <<'PY'
import os
from ui_driver import Editor, fail

work = os.environ["WORK"]
lib = os.path.join(work, "lib.json")
out = os.path.join(work, "out")
ed = Editor(os.environ["EDITOR_BIN"], [lib], work)
ed.wait(lambda m: m["state"]["path"] == lib, "the library")

def open_dialog(item):
    ed.click("Menu/Export")
    ed.click("Menu/Export/" + item)
    m = ed.wait(lambda m: m["state"]["modal"] == "file dialog" and m["state"]["file_dialog"],
                "the export dialog")
    return os.path.dirname(m["state"]["file_dialog"])

def type_path(path):
    ed.type_into("file dialog/##path", path, lambda m: m["widgets"]["file dialog/##path"]["value"])

if open_dialog("Video of the phrase…") != work:
    fail("the first export does not open next to the library")
type_path(os.path.join(out, "clip.txt"))
ed.click("file dialog/Export")
m = ed.wait(lambda m: "not a video" in m["state"]["file_dialog_error"], "the refusal")
ed.click("file dialog/Cancel")
ed.wait(lambda m: m["state"]["modal"] == "", "the dialog closed")
where = open_dialog("PNG of the view…")
if where != work:
    fail("after a refused export the dialog opens in %s, not where the last export went (none: "
         "next to the library, %s)" % (where, work))
type_path(os.path.join(out, "face.png"))
ed.click("file dialog/Export")
ed.wait(lambda m: m["state"]["modal"] == "" and m["state"]["status"].startswith("Wrote"),
        "the PNG written")
if not os.path.exists(os.path.join(out, "face.png")):
    fail("no PNG written")
where = open_dialog("PNG of the view…")
if where != out:
    fail("after a PNG written to %s the dialog opens in %s" % (out, where))
ed.click("file dialog/Cancel")
ed.wait(lambda m: m["state"]["modal"] == "", "the dialog closed")

# A failed glTF export (its job cannot write into a folder that does not exist).
ed.type_into("Timeline/Text", "мама", lambda m: m["state"]["text"])
ed.key("Return")
ed.wait(lambda m: m["state"]["spoken_text"] == "мама", "the timeline")
open_dialog("glTF of the phrase…")
type_path(os.path.join(work, "missing", "face.glb"))
ed.click("file dialog/Export")
m = ed.wait(lambda m: m["state"]["modal"] == "Error", "the failed export", timeout=120)
print("failed as expected:", m["state"]["error"])
ed.click("Error/OK")
ed.wait(lambda m: m["state"]["modal"] == "", "the error closed")
where = open_dialog("PNG of the view…")
if where != out:
    fail("after a failed export the dialog opens in %s, not %s" % (where, out))
ed.click("file dialog/Cancel")
ed.key("ctrl+q")
ed.wait_exit()
PY
