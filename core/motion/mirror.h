// Left/right mirroring of a clip across the world's YZ plane, joints paired by name.
#pragma once

#include <vector>

#include "core/motion/clip.h"

namespace motionstyle {

// How one skeleton mirrors: each joint's partner (Foot_L <-> Foot_R, itself for the spine) and
// the reflection of its local frame. Built once per skeleton and clip, shared read-only.
struct MirrorPlan {
  std::vector<int> partner;    // Joint index of the mirror-image joint.
  std::vector<Vec3> reflection;  // Diagonal of the local-frame reflection (each +1 or -1).
};

// The partner of a joint name: swaps _L/_R, Left/Right, left/right, .L/.R, L_/R_ where present.
std::string mirrored_joint_name(const std::string& name);

// Works out each joint's partner and local reflection. The reflection must carry the joint's
// children onto its partner's children (rest offsets); where that leaves a choice (bones along
// one axis), the one whose mirrored world rotations best match the partner's over `poses` wins.
MirrorPlan plan_mirror(const Skeleton& skeleton, const PoseSequence& poses);

// Mirrors poses: mirroring twice gives back the input.
PoseSequence mirror(const Skeleton& skeleton, const PoseSequence& poses, const MirrorPlan& plan);

// Mirrors a clip's channels, keeping its skeleton and channel layout.
Clip mirror(const Clip& clip);

}  // namespace motionstyle
