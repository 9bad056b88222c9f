// An answer written back at its clip's own frame rate (a CMU walk's 120 fps, Xbot's 24) is
// resampled from the model's 30 fps joint by joint, each rotation interpolated on its own. That
// bends the path of an ankle between the model's frames: a planted foot of a 120 fps walk dipped
// 0.8 cm and rose again between every two of them, fast enough (30 cm/s) that a contact
// detector read it as lifting off four times a stance.
#pragma once

#include "core/motion/body_joints.h"
#include "core/motion/clip.h"

namespace motionstyle {

// Turns each leg of `resampled` (its thigh and shin, frame by frame) so that the ankle lies
// where `model_rate` puts it, interpolated between the model's frames, bending the knee as it
// was and keeping the foot's world orientation. Both clips are on one skeleton, whose legs
// `body` names; a leg whose ankle does not hang from its thigh through one knee is left as it is.
void keep_ankle_paths_between_frames(const Clip& model_rate, const BodyJoints& body, Clip* resampled);

}  // namespace motionstyle
