#!/usr/bin/env bash
# What a new user tripped on (issue 22), in the real window under Xvfb:
# - every shipped library's pose keys (IPA in English: ɪ ɛ ʌ ɔ ʊ ə ɝ ː θ ð ʃ ʒ ɹ ŋ; Cyrillic;
#   Ukrainian ʼ) are drawn from the font atlas: no label of the pose list, the timeline's
#   segments or the phonemes' labels has a character the atlas lacks (ImGui's "?").
set -euo pipefail
source "$(dirname "$0")/common.bash" "$@"
for l in en ru uk; do cp "$src/poses/$l.json" "$work/$l.json"; done

drive <<'PY'
import json, os
from ui_driver import Editor, fail

work = os.environ["WORK"]
env = {"ALSOFT_DRIVERS": "no-such-driver"}

def missing(m):
    return {k: w["missing_glyphs"] for k, w in m["widgets"].items() if "missing_glyphs" in w}

for lang in ("en", "ru", "uk"):
    lib = os.path.join(work, lang + ".json")
    with open(lib, encoding="utf-8") as f:
        keys = [p["key"] for p in json.load(f)["poses"]]
    ed = Editor(os.environ["EDITOR_BIN"], [lib], work, env)
    m = ed.wait(lambda m: m["state"]["path"] == lib and
                all("Library/Poses/pose list/" + k in m["widgets"] for k in keys),
                "the pose list of " + lang)
    bad = missing(m)
    print("%s: %d keys, %d labels without glyphs" % (lang, len(keys), len(bad)))
    if bad:
        fail("%s: labels drawn with the fallback glyph: %s" % (lang, json.dumps(bad, ensure_ascii=False)[:600]))
    ed.kill()
print("PASS")
PY
