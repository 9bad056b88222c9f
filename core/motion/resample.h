// Changing a clip's frame rate: slerp for rotations, linear for translations.
#pragma once

#include "core/motion/clip.h"

namespace motionstyle {

constexpr double kModelFrameTime = 1.0 / 30.0;  // The models run at 30 fps.

// Samples `poses` every `frame_time` seconds over the same duration (the last sample falls at or
// before the last input frame).
PoseSequence resample(const PoseSequence& poses, double frame_time);

// The same for a clip's channels; the skeleton and channel layout are kept.
Clip resample(const Clip& clip, double frame_time);

}  // namespace motionstyle
