# blender -b -P render_obj.py -- IN.obj OUT.png CX CY CZ SCALE [side]
import bpy, sys, math
a = sys.argv[sys.argv.index('--') + 1:]
obj, png = a[0], a[1]
cx, cy, cz, scale = map(float, a[2:6])
side = len(a) > 6 and a[6] == 'side'
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.obj(filepath=obj, axis_forward='-Z', axis_up='Y')
for o in bpy.context.scene.objects:
    if o.type == 'MESH':
        for p in o.data.polygons: p.use_smooth = True
scene = bpy.context.scene
cam = bpy.data.cameras.new('c'); cam.type = 'ORTHO'; cam.ortho_scale = scale
co = bpy.data.objects.new('c', cam); scene.collection.objects.link(co); scene.camera = co
# Blender is Z-up after import: mesh (x, y, z) -> (x, -z, y)
if side:
    co.location = (cx + 100 * scale, -cz, cy); co.rotation_euler = (math.pi / 2, 0, math.pi / 2)
else:
    co.location = (cx, -cz - 100 * scale, cy); co.rotation_euler = (math.pi / 2, 0, 0)
cam.clip_end = 1000 * scale
scene.render.engine = 'BLENDER_WORKBENCH'
scene.display.shading.light = 'STUDIO'
scene.display.shading.color_type = 'OBJECT'
scene.render.resolution_x = 600; scene.render.resolution_y = 600
scene.render.filepath = png
bpy.ops.render.render(write_still=True)
