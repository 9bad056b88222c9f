// Rigs of other rest poses and joint names (a user's Mixamo, CMU or Blender rig) that
// motionstyle-eval repeats the style experiment on: each content and style clip of the capture
// retargeted onto the rig (rest_pose.h), restyled there, and judged as the engine reads it.
#pragma once

#include <memory>
#include <string>

#include "core/motion/skeleton.h"
#include "core/motion/status.h"

namespace motionstyle {

struct OtherRig {
  std::string name;  // The file's name without its folder and extension.
  std::shared_ptr<const Skeleton> skeleton;  // Y up, centimetres, as import_clip reads it.
  JointNameMap names;
};

// The rig of a clip file (BVH, or glTF by the extension .glb or .gltf), read as the service
// reads a user's file: its units, up axis and joint names found by import_clip.
Result<OtherRig> load_other_rig(const std::string& path);

}  // namespace motionstyle
