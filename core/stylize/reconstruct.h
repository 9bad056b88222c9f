// The models' output (pose features and hip velocity at 30 fps, at the model's size) turned back
// into a clip on the input's own skeleton, channel layout and frame rate.
#pragma once

#include <array>
#include <vector>

#include "core/motion/analysis.h"
#include "core/stylize/foot_lock.h"

namespace motionstyle {

// What reading a rig changed in the model's view of it, undone on the way out.
struct RigReading {
  RestPoseRetarget retarget;  // Its rotations turned into the capture's (rest_pose.h).
  // The rig's own floors of the ankles and of the toes over those of the model's view of it
  // (model cm): moved onto the capture's bone lengths, a foot can rest pitched otherwise. Used
  // with a retarget, where the answer's feet are set on the rig's floors.
  double ankle_floor_shift = 0, toe_floor_shift = 0;
  // The capture skeleton's thighs ({left, right}) from its hips at rest (model cm, the hips'
  // frame): where a rig read with a retarget had its thighs put (rig_proportions.h), and what
  // the answer's legs are moved back from, onto the rig's own hip joints.
  std::array<Vec3, 2> model_thigh_offset{};
};

// What the manifold decoder produced for a whole clip, blended over its windows.
struct GeneratedMotion {
  std::vector<float> features;  // frames x (21 joints x 12), denormalised, model cm.
  HipVelocity hip;              // Model cm per frame, and yaw rate.
  int frames() const { return hip.frames(); }
};

// Rotations come from the features' 6D rotations (world rotations in the local frame), the root
// path from integrating the hip velocity from the input's first root position and facing, and
// the hips' height from the features. Joints the model does not know keep the input's local
// rotations; offsets and channel order are the input's. `position_scale` is the one the input
// was analysed with (model cm per input cm). `planted`, when given (per model frame, 30 fps),
// pins the feet where it says they touch (foot_lock.h), the hips coming down (by at most 4 cm)
// where a planted leg could not otherwise reach its pinned ankle. The result is resampled to the
// input's frame rate.
// With `rig`, the decoded rotations are turned back from the capture skeleton's into the rig's
// own and the feet set on the rig's own floors. `labels` says what `planted` holds (foot_lock.h).
Clip reconstruct_clip(const ClipAnalysis& input, const GeneratedMotion& motion, const JointNameMap& names,
                      double position_scale, const ContactLabels* planted = nullptr, const RigReading* rig = nullptr,
                      PlantedLabels labels = PlantedLabels::kDecoded);

}  // namespace motionstyle
