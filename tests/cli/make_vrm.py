#!/usr/bin/env python3
"""Makes a VRM 1.0 file from the VALID avatar (tests/data/heads/valid-avatar), for the
character export's VRM path: no real VRM is at hand (docs/CHARACTER.md says the VRM path was
tested on this converted file). The avatar's Mixamo/Rocketbox-style rig (Hips, Spine, Spine1,
Spine2, Neck, Head, LeftArm, LeftForeArm, LeftHand, LeftUpLeg, ...) is mapped onto VRM's
humanoid bones; meta names the avatar's author and licence; expressions are left for the
export to bind. The GLB's binary chunk is copied unchanged (still meshopt-compressed).

Usage: make_vrm.py IN.glb OUT.vrm
"""
import json
import struct
import sys

BONES = {
    "hips": "Hips", "spine": "Spine", "chest": "Spine1", "upperChest": "Spine2", "neck": "Neck",
    "head": "Head", "leftEye": "LeftEye", "rightEye": "RightEye",
}
for side, Side in (("left", "Left"), ("right", "Right")):
    BONES.update({
        f"{side}Shoulder": f"{Side}Shoulder", f"{side}UpperArm": f"{Side}Arm",
        f"{side}LowerArm": f"{Side}ForeArm", f"{side}Hand": f"{Side}Hand",
        f"{side}UpperLeg": f"{Side}UpLeg", f"{side}LowerLeg": f"{Side}Leg",
        f"{side}Foot": f"{Side}Foot", f"{side}Toes": f"{Side}ToeBase",
        f"{side}ThumbMetacarpal": f"{Side}HandThumb1", f"{side}ThumbProximal": f"{Side}HandThumb2",
        f"{side}ThumbDistal": f"{Side}HandThumb3",
    })
    for finger, Finger in (("Index", "Index"), ("Middle", "Middle"), ("Ring", "Ring"),
                           ("Little", "Pinky")):
        for n, part in ((1, "Proximal"), (2, "Intermediate"), (3, "Distal")):
            BONES[f"{side}{finger}{part}"] = f"{Side}Hand{Finger}{n}"


def main(src, dst):
    data = open(src, "rb").read()
    magic, version, length = struct.unpack_from("<4sII", data, 0)
    assert magic == b"glTF" and version == 2 and length == len(data), "not a GLB 2"
    json_length, json_type = struct.unpack_from("<II", data, 12)
    assert json_type == 0x4E4F534A
    doc = json.loads(data[20:20 + json_length])
    rest = data[20 + json_length:]
    index = {node.get("name"): i for i, node in enumerate(doc["nodes"])}
    missing = [bone for bone in BONES.values() if bone not in index]
    if missing:
        sys.exit(f"make_vrm.py: {src} has no node {missing[0]} (not the VALID avatar's rig?)")
    doc["extensions"] = doc.get("extensions", {})
    doc["extensions"]["VRMC_vrm"] = {
        "specVersion": "1.0",
        "meta": {
            "name": "VALID White_M_1_Casual (converted for articula's tests)",
            "version": "1",
            "authors": ["Tiffany Do (VALID avatars)"],
            "copyrightInformation": "MIT (c) 2022 Tiffany Do",
            "licenseUrl": "https://vrm.dev/licenses/1.0/",
            "avatarPermission": "everyone",
            "commercialUsage": "personalNonProfit",
            "allowRedistribution": True,
            "modification": "allowModification",
        },
        "humanoid": {"humanBones": {vrm: {"node": index[name]} for vrm, name in BONES.items()}},
        "expressions": {"preset": {}},
    }
    used = doc.setdefault("extensionsUsed", [])
    if "VRMC_vrm" not in used:
        used.append("VRMC_vrm")
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    out = struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(text) + len(rest))
    out += struct.pack("<II", len(text), 0x4E4F534A) + text + rest
    open(dst, "wb").write(out)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
