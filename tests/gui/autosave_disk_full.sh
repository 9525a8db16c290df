#!/usr/bin/env bash
# Autosave and Save to a full disk, in the real editor window under Xvfb. The editor's state
# directory (so its recovery files) and the library are on a 1 MiB tmpfs that is filled up
# after the first autosave:
# - the editor keeps running, says that autosave failed naming the recovery file, keeps the
#   previous recovery file as it was (no temp files left) and loses nothing in the document;
# - Save fails with a message naming the library and the reason, the old file is unchanged;
# - once there is room again, autosave and Save work and the saved file has every edit.
# Mounting a tmpfs needs root: as a user the test runs itself again in a user namespace
# (unshare -rm); where neither works it is skipped (exit 77) saying so.
set -euo pipefail
if [ "$(id -u)" != 0 ] && [ -z "${ARTICULA_IN_USERNS:-}" ]; then
    if unshare -rm true 2>/dev/null; then
        ARTICULA_IN_USERNS=1 exec unshare -rm bash "$0" "$@"
    fi
    echo "SKIP: not root and no user namespaces (unshare -rm): cannot mount a small tmpfs"
    exit 77
fi
source "$(dirname "$0")/common.bash" "$@"
full=$work/full
mkdir -p "$full"
if ! mount -t tmpfs -o size=1m tmpfs "$full" 2>/dev/null; then
    echo "SKIP: cannot mount a tmpfs here (mount -t tmpfs failed)"
    exit 77
fi
trap 'umount "$full" 2>/dev/null; rm -rf "$work"' EXIT
cp "$src/tests/data/libraries/editor_face.json" "$full/lib.json"

drive <<'EOF'
import json, os, subprocess, time
from ui_driver import Editor, fail

work = os.environ["WORK"]
full = os.path.join(work, "full")
lib = os.path.join(full, "lib.json")
state = os.path.join(full, "state")
recovery_dir = os.path.join(state, "recovery")
filler = os.path.join(full, "filler")

def recovery_files():
    return sorted(os.listdir(recovery_dir)) if os.path.isdir(recovery_dir) else []

def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()

def fill_disk():
    subprocess.run(["dd", "if=/dev/zero", "of=" + filler, "bs=4k"], capture_output=True)
    if os.statvfs(full).f_bavail != 0:
        fail("the tmpfs is not full")

def jaw(library_json, pose):
    p = next(p for p in library_json["poses"] if p["key"] == pose)
    return p["muscles"]["jaw"]["r0"]

original = read_bytes(lib)
ed = Editor(os.environ["EDITOR_BIN"], [lib], work, {"ARTICULA_STATE_DIR": state})
pose = "а"
ed.click("Library/Poses/pose list/" + pose)
ed.wait(lambda m: m["state"]["selected_pose"] == pose, "pose selected")

# A first edit is autosaved while there is room.
ed.drag("Inspector/pose/jaw/r0", 40, fx=0.5)
m = ed.wait(lambda m: m["state"]["dirty"], "the first edit")
first = m["state"]["selected_pose_muscles"]["jaw"]["r0"]
ed.wait(lambda m: len(recovery_files()) == 1, "the first autosave", timeout=15)
recovery = os.path.join(recovery_dir, recovery_files()[0])
ed.wait(lambda m: abs(jaw(json.loads(read_bytes(recovery))["library"], pose) - first) < 1e-6,
        "the recovery file to hold the first edit", timeout=15)
kept = read_bytes(recovery)
print("autosaved:", recovery, len(kept), "bytes")

# The disk fills up; a second edit cannot be autosaved.
fill_disk()
ed.drag("Inspector/pose/jaw/r0", 40, fx=0.8)
m = ed.wait(lambda m: m["state"]["selected_pose_muscles"]["jaw"]["r0"] != first, "the second edit")
second = m["state"]["selected_pose_muscles"]["jaw"]["r0"]
m = ed.wait(lambda m: "autosave failed" in m["state"]["status"], "the autosave warning", timeout=15)
warning = m["state"]["status"]
print("warning:", warning)
if recovery not in warning or "No space left on device" not in warning:
    fail("the warning does not name the recovery file and the reason: " + warning)
if read_bytes(recovery) != kept:
    fail("the failed autosave changed the previous recovery file")
if recovery_files() != [os.path.basename(recovery)]:
    fail("the failed autosave left files behind: %s" % recovery_files())
# Later retries fail the same way and still keep the warning up.
time.sleep(4)
m = ed.fresh()
if "autosave failed" not in m["state"]["status"] or read_bytes(recovery) != kept:
    fail("a later autosave attempt lost the warning or changed the recovery file")
if not m["state"]["dirty"] or m["state"]["selected_pose_muscles"]["jaw"]["r0"] != second:
    fail("the document lost the edit")

# Save to the full disk: a message naming the file and the reason; the old file is unchanged.
ed.move(5, 300)
ed.key("ctrl+s")
m = ed.wait(lambda m: m["state"]["modal"] == "Error", "the save error")
print("save error:", m["state"]["error"].strip())
if lib not in m["state"]["error"] or "No space left on device" not in m["state"]["error"]:
    fail("the save error does not name the file and the reason")
if read_bytes(lib) != original:
    fail("a failed save changed the library file")
if sorted(os.listdir(full)) != ["filler", "lib.json", "state"]:
    fail("the failed save left files behind: %s" % os.listdir(full))
ed.click("Error/OK")
m = ed.wait(lambda m: m["state"]["modal"] == "", "the error closed")
if not m["state"]["dirty"] or m["state"]["selected_pose_muscles"]["jaw"]["r0"] != second:
    fail("the failed save changed the document")

# Room again: the next autosave holds the second edit, Save writes it and drops the recovery.
os.remove(filler)
ed.wait(lambda m: os.path.exists(recovery) and
        abs(jaw(json.loads(read_bytes(recovery))["library"], pose) - second) < 1e-6,
        "an autosave with the second edit", timeout=15)
ed.move(5, 300)
ed.key("ctrl+s")
ed.wait(lambda m: not m["state"]["dirty"], "saving with room")
if abs(jaw(json.loads(read_bytes(lib)), pose) - second) > 1e-6:
    fail("the saved file lacks the edit")
ed.wait(lambda m: not recovery_files(), "the recovery file to go after saving", timeout=10)
ed.key("ctrl+q")
if ed.wait_exit() != 0:
    fail("the editor did not quit cleanly")
print("PASS")
EOF
