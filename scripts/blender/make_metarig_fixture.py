# Makes tests/data/blender_metarig/: a Blender character rig animated by retargeting a capture
# walk onto it in Blender, as a technical director does it, and written by Blender's own
# exporters (Debian's Blender 3.4):
#
#   blender --background --factory-startup --python scripts/blender/make_metarig_fixture.py -- \
#       data/samples tests/data/blender_metarig
#
# The rig is Rigify's "Human (Meta-Rig)" (the rigify add-on that ships with Blender), its face
# bones removed (the fingers, palms, breasts, pelvis and heel bones kept: joints the model does
# not know), scaled to the capture's leg length, and its hip bone ("spine") started at the
# thighs' height, where the capture's Hips joint is. Its rest pose is Rigify's own: arms angled
# down and forward, bent elbows, knees slightly bent forward, bone rolls of its own.
# Frames 30-189 of dataset-2_walk_normal_001 (160 frames, 5.3 s at 30 fps) are retargeted onto
# it by constraints: the hip bone copies the capture's Hips position; every mapped bone aims
# (Damped Track) at the capture joint at its end; the hip bone and the chest (spine.003) turn
# about their own axis to face their left toward the capture's left hip and left shoulder
# (Locked Track). The animation is then baked to keys (visual keying) and the constraints and the
# capture removed.
#
#   metarig_walk.bvh  Blender's BVH export with its defaults (Z up, every bone with location
#                     and rotation channels, bone names as Blender has them: "spine.001",
#                     "thigh.L", "f_index.01.L").
#   metarig_walk.glb  glTF 2.0 binary with a small mesh skinned to the rig (one box per
#                     deforming bone), as a character file has one.
import builtins
import os
import sys

import bpy

# Debian's Blender 3.4 runs on Python 3.11, which removed open()'s 'U' mode that its BVH importer
# still asks for; drop the letter.
_open = builtins.open
builtins.open = lambda file, mode="r", *a, **k: _open(file, mode.replace("U", ""), *a, **k)

args = sys.argv[sys.argv.index("--") + 1:]
samples, out_dir = args[0], args[1]
os.makedirs(out_dir, exist_ok=True)
CLIP, FIRST, COUNT = "dataset-2_walk_normal_001", 30, 160

# Metarig bone: (capture joint it aims at, 0 at that joint's head or 1 at its bone's tail).
AIMS = {"spine": ("Spine", 0), "spine.001": ("Chest", 0), "spine.002": ("Chest", 0), "spine.003": ("Neck", 0),
        "spine.004": ("Head", 0), "spine.005": ("Head", 0), "spine.006": ("Head", 1)}
for side, s in (("_L", ".L"), ("_R", ".R")):
    AIMS.update({"shoulder" + s: ("UpperArm" + side, 0), "upper_arm" + s: ("LowerArm" + side, 0),
                 "forearm" + s: ("Hand" + side, 0), "hand" + s: ("Hand" + side, 1),
                 "thigh" + s: ("LowerLeg" + side, 0), "shin" + s: ("Foot" + side, 0),
                 "foot" + s: ("Toes" + side, 0), "toe" + s: ("Toes" + side, 1)})
# Bones turned about their own axis: their +X (the rig's left) toward this capture joint.
FACING = {"spine": "UpperLeg_L", "spine.003": "UpperArm_L"}


def excerpt():
    with open(os.path.join(samples, CLIP + ".bvh")) as f:
        lines = f.read().splitlines()
    motion = lines.index("MOTION")
    path = os.path.join(bpy.app.tempdir, "excerpt.bvh")
    with open(path, "w") as f:
        f.write("\n".join(lines[:motion + 1] + ["Frames: %d" % COUNT, lines[motion + 2]] +
                          lines[motion + 3 + FIRST:motion + 3 + FIRST + COUNT]) + "\n")
    return path


def world(armature, bone):
    return armature.matrix_world @ armature.data.bones[bone].head_local


bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.preferences.addon_enable(module="rigify")
bpy.ops.import_anim.bvh(filepath=excerpt(), global_scale=0.01, update_scene_fps=True, update_scene_duration=True)
capture = bpy.context.selected_objects[0]
bpy.context.scene.frame_set(1)

bpy.ops.object.armature_human_metarig_add()
rig = bpy.context.object
bpy.ops.object.mode_set(mode="EDIT")
bones = rig.data.edit_bones
face = [b for b in bones if any(p.name == "spine.006" for p in b.parent_recursive)]
for b in face:
    bones.remove(b)
bpy.ops.object.mode_set(mode="OBJECT")
capture_leg = (world(capture, "UpperLeg_L") - world(capture, "Foot_L")).length
rig_leg = (world(rig, "thigh.L") - world(rig, "foot.L")).length
rig.scale = [capture_leg / rig_leg] * 3
bpy.ops.object.transform_apply(location=False, rotation=False, scale=True)
bpy.ops.object.mode_set(mode="EDIT")
hip = rig.data.edit_bones["spine"]
hip.head.z = rig.data.edit_bones["thigh.L"].head.z + 0.022
bpy.ops.object.mode_set(mode="POSE")

for name, (joint, head_tail) in AIMS.items():
    bone = rig.pose.bones[name]
    if name == "spine":
        c = bone.constraints.new("COPY_LOCATION")
        c.target, c.subtarget = capture, "Hips"
    c = bone.constraints.new("DAMPED_TRACK")
    c.target, c.subtarget, c.head_tail = capture, joint, head_tail
    if name in FACING:
        c = bone.constraints.new("LOCKED_TRACK")
        c.target, c.subtarget = capture, FACING[name]
        c.track_axis, c.lock_axis = "TRACK_X", "LOCK_Y"

scene = bpy.context.scene
scene.frame_start, scene.frame_end = 1, COUNT
bpy.ops.pose.select_all(action="SELECT")
bpy.ops.nla.bake(frame_start=1, frame_end=COUNT, only_selected=False, visual_keying=True, clear_constraints=True,
                 bake_types={"POSE"})
rig.animation_data.action.name = "walk"
bpy.ops.object.mode_set(mode="OBJECT")
bpy.data.objects.remove(capture)
rig.name = rig.data.name = "metarig"

bpy.ops.object.select_all(action="DESELECT")
rig.select_set(True)
bpy.context.view_layer.objects.active = rig
bpy.ops.export_anim.bvh(filepath=os.path.join(out_dir, "metarig_walk.bvh"), frame_start=1, frame_end=COUNT)

mesh = bpy.data.meshes.new("Body")
vertices, faces, owners = [], [], []
box = [(-1, -1, -1), (1, -1, -1), (1, 1, -1), (-1, 1, -1), (-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]
box_faces = [(0, 1, 2, 3), (4, 7, 6, 5), (0, 4, 5, 1), (1, 5, 6, 2), (2, 6, 7, 3), (3, 7, 4, 0)]
for bone in rig.data.bones:
    if not bone.use_deform:
        continue
    head = rig.matrix_world @ bone.head_local
    base = len(vertices)
    vertices += [(head.x + 0.02 * x, head.y + 0.02 * y, head.z + 0.02 * z) for x, y, z in box]
    faces += [tuple(base + i for i in f) for f in box_faces]
    owners.append((bone.name, range(base, base + 8)))
mesh.from_pydata(vertices, [], faces)
body = bpy.data.objects.new("Body", mesh)
scene.collection.objects.link(body)
for name, indices in owners:
    body.vertex_groups.new(name=name).add(list(indices), 1.0, "REPLACE")
body.parent = rig
body.modifiers.new("Armature", "ARMATURE").object = rig
bpy.ops.export_scene.gltf(filepath=os.path.join(out_dir, "metarig_walk.glb"), export_format="GLB")
