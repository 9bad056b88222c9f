// Forward kinematics: local joint transforms to world positions and rotations.
#pragma once

#include <vector>

#include "core/motion/clip.h"

namespace motionstyle {

// World-space transforms of every joint for every frame (cm, Y up).
struct GlobalPoses {
  int frames = 0;
  int joints = 0;
  std::vector<Vec3> positions;  // frames x joints.
  std::vector<Quat> rotations;  // frames x joints.

  const Vec3& position(int f, int j) const { return positions[static_cast<size_t>(f) * joints + j]; }
  const Quat& rotation(int f, int j) const { return rotations[static_cast<size_t>(f) * joints + j]; }
};

// Computes world transforms; `skeleton` must be the one `poses` were decoded with.
GlobalPoses forward_kinematics(const Skeleton& skeleton, const PoseSequence& poses);

// Convenience: decode a clip's channels and run forward kinematics.
GlobalPoses forward_kinematics(const Clip& clip);

}  // namespace motionstyle
