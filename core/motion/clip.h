// A motion clip as a file holds it (channel values), and as kinematics uses it (poses).
#pragma once

#include <memory>
#include <vector>

#include "core/motion/math.h"
#include "core/motion/skeleton.h"
#include "core/motion/status.h"

namespace motionstyle {

// A skeleton and its animation as raw channel values: what a BVH file holds, kept exactly so
// that writing it back reproduces the input.
struct Clip {
  std::shared_ptr<const Skeleton> skeleton;  // Shared, immutable.
  double frame_time = 1.0 / 30.0;            // Seconds per frame.
  int frames = 0;
  std::vector<double> values;  // frames x skeleton->channel_count(), row-major; degrees and cm.

  double fps() const { return 1.0 / frame_time; }
  const double* frame(int f) const { return values.data() + static_cast<size_t>(f) * stride(); }
  double* frame(int f) { return values.data() + static_cast<size_t>(f) * stride(); }
  int stride() const { return skeleton->channel_count(); }
};

// Per-frame local joint transforms: what kinematics, resampling and mirroring work on.
struct PoseSequence {
  int frames = 0;
  int joints = 0;
  double frame_time = 1.0 / 30.0;
  std::vector<Quat> rotations;     // frames x joints, local to the parent.
  std::vector<Vec3> translations;  // frames x joints, local to the parent (cm).

  Quat& rotation(int f, int j) { return rotations[static_cast<size_t>(f) * joints + j]; }
  const Quat& rotation(int f, int j) const { return rotations[static_cast<size_t>(f) * joints + j]; }
  Vec3& translation(int f, int j) { return translations[static_cast<size_t>(f) * joints + j]; }
  const Vec3& translation(int f, int j) const {
    return translations[static_cast<size_t>(f) * joints + j];
  }
};

// Channel values to local transforms. A joint without position channels gets its offset.
PoseSequence decode_poses(const Clip& clip);

// Local transforms back to channel values for `skeleton`. Euler angles follow the previous
// frame (and, for frame 0, `first_frame_hint` when given: a row of channel values) so curves
// stay continuous.
Clip encode_poses(std::shared_ptr<const Skeleton> skeleton, const PoseSequence& poses,
                  const double* first_frame_hint = nullptr);

// The clip played backwards, frame for frame: a walk becomes a backward walk.
Clip time_reversed(const Clip& clip);

}  // namespace motionstyle
