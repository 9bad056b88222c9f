// In-place locomotion: a walk or run cycle exported "in place" (Mixamo's option, most game
// loops), the hips held over one spot while each planted foot slides backward under the body,
// as on a treadmill. Read as it is, every contact detector sees feet that never stand still, and
// the model sees a body standing with walking legs. Carried along against the belt, the clip is a
// walk over the ground like the capture's; the answer is put back on the belt.
#pragma once

#include <optional>

#include "core/motion/body_joints.h"
#include "core/motion/kinematics.h"

namespace motionstyle {

// Slower than this (cm/s), a belt would be a planted foot's slip; contact detection's own
// speed threshold (ContactThresholds), past which a foot reads as moving.
constexpr double kMinBeltSpeed = 30.0;

// The belt's ground velocity (cm per second, world x and z; y 0): the velocity most feet near
// the floor share, when that is at least kMinBeltSpeed, most of them share it, and the hips' net
// travel is well under it. None for clips that travel, stand or turn on the spot.
std::optional<Vec3> treadmill_belt(const GlobalPoses& poses, const BodyJoints& body, double frame_time);

// Every position of frame f moved by `per_frame` times f: with minus the belt's velocity per
// frame, the body walks off the belt; with plus, back onto it.
void carry_along(GlobalPoses* poses, const Vec3& per_frame);

// `poses` (at `frame_time` seconds a frame) walked off their belt when they have one; returns
// the belt (as treadmill_belt), or none and the poses as they were.
std::optional<Vec3> walk_off_treadmill(GlobalPoses* poses, const BodyJoints& body, double frame_time);

}  // namespace motionstyle
