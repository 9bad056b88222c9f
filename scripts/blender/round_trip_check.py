# Imports a clip and the service's answer to it into headless Blender, with the importers'
# default settings, and checks that the answer looks like the input apart from the style:
# the same bones, frame range and rate, the character upright in Blender's Z-up world, and the
# hips travelling as far, in the same direction, at the same height. Prints what it measured as
# JSON; exits 1 when a check fails.
#
#   blender --background --factory-startup --python scripts/blender/round_trip_check.py -- INPUT ANSWER [UP]
#
# INPUT and ANSWER are both .bvh or both .glb. UP (BVH only): "z" for a file Blender wrote from
# its Z-up world, imported with axis_up='Z', axis_forward='Y' (no conversion), as a TD brings
# such a file back; "y" (default) for the importer's defaults.
import builtins
import json
import math
import sys

import bpy
import numpy

# Debian 12's Blender 3.4 runs on Python 3.11 and numpy 1.24, which its importers predate: the
# BVH importer asks open() for the removed 'U' mode, the glTF importer for numpy.bool.
_open = builtins.open
builtins.open = lambda file, mode="r", *a, **k: _open(file, mode.replace("U", ""), *a, **k)
if not hasattr(numpy, "bool"):
    numpy.bool = bool

args = sys.argv[sys.argv.index("--") + 1:]
input_path, answer_path = args[0], args[1]
bvh_axes = {"axis_up": "Z", "axis_forward": "Y"} if len(args) > 2 and args[2] == "z" else {}


def load(path):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    if path.lower().endswith(".bvh"):
        bpy.ops.import_anim.bvh(filepath=path, update_scene_fps=True, update_scene_duration=True, **bvh_axes)
    else:
        bpy.ops.import_scene.gltf(filepath=path)
    scene = bpy.context.scene
    armature = next(o for o in scene.objects if o.type == "ARMATURE")
    if armature.animation_data is None or armature.animation_data.action is None:
        raise SystemExit(f"{path}: the armature has no animation")
    start, end = (int(round(v)) for v in armature.animation_data.action.frame_range)
    meshes = sorted(o.name for o in scene.objects if o.type == "MESH")
    hips = armature.pose.bones["Hips"]
    head = armature.pose.bones["Head"]
    path_points, heights, upright = [], [], []
    for frame in range(start, end + 1):
        scene.frame_set(frame)
        world = armature.matrix_world
        h = world @ hips.head
        path_points.append((h.x, h.y))
        heights.append(h.z)
        upright.append((world @ head.head).z - h.z)
    travel = sum(math.dist(a, b) for a, b in zip(path_points, path_points[1:]))
    return {
        "bones": sorted(b.name for b in armature.data.bones),
        "frames": end - start + 1,
        "fps": scene.render.fps / scene.render.fps_base,
        "meshes": meshes,
        "travel": travel,
        "displacement": [path_points[-1][0] - path_points[0][0], path_points[-1][1] - path_points[0][1]],
        "hip_height": sum(heights) / len(heights),
        "head_above_hips": min(upright),
    }


def angle(a, b):
    return abs(math.degrees(math.atan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1])))


given, answer = load(input_path), load(answer_path)
checks = {
    "same bones": given["bones"] == answer["bones"],
    "same frame count (within 1)": abs(given["frames"] - answer["frames"]) <= 1,
    "same rate": abs(given["fps"] - answer["fps"]) < 0.01,
    "same meshes": given["meshes"] == answer["meshes"],
    "upright (head above hips on every frame)": answer["head_above_hips"] > 0,
    "travel within 10%": abs(answer["travel"] - given["travel"]) <= 0.10 * given["travel"],
    "direction within 10 degrees": angle(given["displacement"], answer["displacement"]) <= 10,
    "hip height within 10%": abs(answer["hip_height"] - given["hip_height"]) <= 0.10 * given["hip_height"],
}
for key in ("bones", "meshes"):
    given[key], answer[key] = len(given[key]), len(answer[key])
print(json.dumps({"input": given, "answer": answer, "checks": checks}, indent=1))
sys.exit(0 if all(checks.values()) else 1)
