// The models' output (pose features and hip velocity at 30 fps, at the model's size) turned back
// into a clip on the input's own skeleton, channel layout and frame rate.
#pragma once

#include <vector>

#include "core/motion/analysis.h"

namespace motionstyle {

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
Clip reconstruct_clip(const ClipAnalysis& input, const GeneratedMotion& motion, const JointNameMap& names,
                      double position_scale, const ContactLabels* planted = nullptr);

}  // namespace motionstyle
