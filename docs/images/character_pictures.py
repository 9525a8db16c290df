# The README's grey close-ups of a character at rest and in а, п, ф, у (docs/images/
# character_valid.png, character_ict.png): Blender's Workbench renders the OBJ that
# `articula character pose` writes, seen from the front, orthographic, 250x250.
#   for k in "" а п ф у; do articula character pose CHAR.json $k -o p${k:-rest}.obj; done
#   blender -b --factory-startup --python docs/images/character_pictures.py -- POSE.obj OUT.png CX CY CZ SIZE
# CX CY CZ: the middle of the picture in the mesh's units (y up, the face towards +z), SIZE its
# width: VALID 0 1.609 0.16 0.085, ICT -0.03 -3.0 13 8.5; then ffmpeg's hstack=inputs=5.
import math
import sys

import bpy

argv = sys.argv[sys.argv.index("--") + 1:]
obj, out, cx, cy, cz, size = argv[0], argv[1], *map(float, argv[2:6])
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.obj(filepath=obj)
scene = bpy.context.scene
for o in scene.objects:
    if o.type == "MESH":
        for poly in o.data.polygons:
            poly.use_smooth = True
scene.render.engine = "BLENDER_WORKBENCH"
scene.display.shading.light = "STUDIO"
scene.display.shading.color_type = "SINGLE"
scene.display.shading.single_color = (0.8, 0.8, 0.8)
scene.display.shading.show_cavity = False
scene.render.resolution_x = scene.render.resolution_y = 250
cam = bpy.data.cameras.new("camera")
cam.type = "ORTHO"
cam.ortho_scale = size
cam.clip_end = 1000
camera = bpy.data.objects.new("camera", cam)
scene.collection.objects.link(camera)
scene.camera = camera
# The OBJ importer turns y-up into Blender's z-up: the mesh's (x, y, z) is Blender's (x, -z, y).
camera.location = (cx, -cz - 1.0, cy)
camera.rotation_euler = (math.pi / 2, 0, 0)
scene.render.filepath = out
bpy.ops.render.render(write_still=True)
