# Makes the Blender round-trip fixtures of tests/data/blender/ from a sample clip, with Debian's
# headless Blender (3.4):
#
#   blender --background --factory-startup --python scripts/blender/make_fixtures.py -- \
#       data/samples/dataset-2_walk_normal_001.bvh tests/data/blender
#
# What a TD gets from Blender's own importers and exporters, each with its default settings
# unless named:
#   walk_z_up.bvh        imported and exported with the defaults: Z up (Blender's world axes),
#                        24 fps, and the frame count of the import
#   walk_y_up.bvh        imported with axis_up='Z', axis_forward='Y' (no axis conversion), so
#                        the export carries the file's own Y-up axes
#   walk.glb             glTF 2.0 binary: the armature, its animation, and a small mesh skinned
#                        to it (one box per bone) so that the file has a skin
#   walk_embedded.gltf   the same as a .gltf with its buffer as a data URI
#   walk_metres.glb      imported with global_scale=0.01 (centimetres to metres, as a TD sets it
#                        for a scene in metres), exported as GLB
#   walk_skinless.glb    the mesh alone, no armature: what must be refused
import builtins
import os
import sys

import bpy

# Debian's Blender 3.4 runs on Python 3.11, which removed open()'s 'U' mode that its BVH importer
# still asks for ("ValueError: invalid mode: 'rU'"); drop the letter.
_open = builtins.open


def _open_without_u(file, mode="r", *args, **kwargs):
    return _open(file, mode.replace("U", ""), *args, **kwargs)


builtins.open = _open_without_u

args = sys.argv[sys.argv.index("--") + 1:]
source, out_dir = args[0], args[1]
os.makedirs(out_dir, exist_ok=True)


def reset():
    bpy.ops.wm.read_factory_settings(use_empty=True)


def import_clip(**options):
    bpy.ops.import_anim.bvh(filepath=source, update_scene_fps=False, update_scene_duration=True, **options)
    return bpy.context.selected_objects[0]


def export_bvh(name):
    bpy.ops.export_anim.bvh(filepath=os.path.join(out_dir, name))


def add_skinned_boxes(armature, size=2.0):
    """One small box per bone at its head, weighted fully to that bone, as one mesh."""
    mesh = bpy.data.meshes.new("Body")
    vertices, faces = [], []
    box = [(-1, -1, -1), (1, -1, -1), (1, 1, -1), (-1, 1, -1), (-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]
    box_faces = [(0, 1, 2, 3), (4, 7, 6, 5), (0, 4, 5, 1), (1, 5, 6, 2), (2, 6, 7, 3), (3, 7, 4, 0)]
    owners = []
    for bone in armature.data.bones:
        head = armature.matrix_world @ bone.head_local
        base = len(vertices)
        vertices += [(head.x + size * x, head.y + size * y, head.z + size * z) for x, y, z in box]
        faces += [tuple(base + i for i in f) for f in box_faces]
        owners.append((bone.name, range(base, base + 8)))
    mesh.from_pydata(vertices, [], faces)
    body = bpy.data.objects.new("Body", mesh)
    bpy.context.scene.collection.objects.link(body)
    for name, indices in owners:
        group = body.vertex_groups.new(name=name)
        group.add(list(indices), 1.0, "REPLACE")
    body.parent = armature
    modifier = body.modifiers.new("Armature", "ARMATURE")
    modifier.object = armature
    material = bpy.data.materials.new("Skin")
    material.diffuse_color = (0.8, 0.5, 0.3, 1.0)
    mesh.materials.append(material)
    return body


def export_gltf(name, file_format, **options):
    bpy.ops.export_scene.gltf(filepath=os.path.join(out_dir, name), export_format=file_format, **options)


reset()
import_clip()
export_bvh("walk_z_up.bvh")

reset()
import_clip(axis_up="Z", axis_forward="Y")
export_bvh("walk_y_up.bvh")

reset()
armature = import_clip()
add_skinned_boxes(armature)
export_gltf("walk.glb", "GLB")
export_gltf("walk_embedded.gltf", "GLTF_EMBEDDED")

reset()
armature = import_clip(global_scale=0.01)
add_skinned_boxes(armature, size=0.02)
export_gltf("walk_metres.glb", "GLB")

reset()
armature = import_clip()
body = add_skinned_boxes(armature)
bpy.data.objects.remove(armature)
export_gltf("walk_skinless.glb", "GLB")
