#!/usr/bin/env bash
# The TD's round trip: clips exported by Blender with its default settings (Z-up BVH, GLB with a
# skinned mesh) restyled by the client's in-process engine, then imported back into headless
# Blender next to the input (scripts/blender/round_trip_check.py compares them).
#   tests/blender/round_trip.sh BLENDER BUILD_DIR SOURCE_DIR
set -euo pipefail
blender=$1 build=$2 root=$3
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fixtures=$root/tests/data/blender

restyle() {  # INPUT OUTPUT STYLE
  "$build/client/motionstyle" transfer --local --threads 1 --models "$root/models/default" \
    --content "$fixtures/$1" --style-name "$3" -o "$out/$2"
}
check() {  # INPUT ANSWER [UP]
  "$blender" --background --factory-startup --python "$root/scripts/blender/round_trip_check.py" -- \
    "$fixtures/$1" "$out/$2" "${3:-y}" 2>&1 | sed -n '/^{/,/^}/p'
  return "${PIPESTATUS[0]}"
}

restyle walk_z_up.bvh walk_z_up.bvh elderly
restyle walk.glb walk.glb exhausted
restyle walk_embedded.gltf walk_embedded.gltf feminine
check walk_z_up.bvh walk_z_up.bvh z
check walk.glb walk.glb
check walk_embedded.gltf walk_embedded.gltf
