#!/usr/bin/env python3
"""Copies a GLB with some extensions taken out of extensionsRequired (they stay in
extensionsUsed), for consumers that refuse a required extension they lack: Debian 12's
Blender 3.4 refuses EXT_texture_webp ("not available on this addon version"), so its check
reads a copy without the requirement (the webp textures are then not shown; the geometry and
the shape keys, which the check reads, are untouched).

Usage: gltf_unrequire.py IN.glb OUT.glb EXTENSION...
"""
import json
import struct
import sys

src, dst, *names = sys.argv[1:]
data = open(src, "rb").read()
json_length = struct.unpack_from("<I", data, 12)[0]
doc = json.loads(data[20:20 + json_length])
doc["extensionsRequired"] = [e for e in doc.get("extensionsRequired", []) if e not in names]
if not doc["extensionsRequired"]:
    del doc["extensionsRequired"]
text = json.dumps(doc, separators=(",", ":")).encode()
text += b" " * (-len(text) % 4)
rest = data[20 + json_length:]
out = struct.pack("<4sII", b"glTF", 2, 20 + len(text) + len(rest)) + struct.pack("<II", len(text), 0x4E4F534A)
open(dst, "wb").write(out + text + rest)
