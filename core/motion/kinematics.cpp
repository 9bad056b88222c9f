#include "core/motion/kinematics.h"

namespace motionstyle {

GlobalPoses forward_kinematics(const Skeleton& skeleton, const PoseSequence& poses) {
  GlobalPoses out;
  out.frames = poses.frames;
  out.joints = poses.joints;
  out.positions.resize(static_cast<size_t>(poses.frames) * poses.joints);
  out.rotations.resize(out.positions.size());
  for (int f = 0; f < poses.frames; ++f) {
    const size_t base = static_cast<size_t>(f) * poses.joints;
    for (int j = 0; j < poses.joints; ++j) {
      const int parent = skeleton.joint(j).parent;
      const Quat& local_rotation = poses.rotations[base + j];
      const Vec3& local_translation = poses.translations[base + j];
      if (parent < 0) {
        out.positions[base + j] = local_translation;
        out.rotations[base + j] = local_rotation;
      } else {
        const Quat& parent_rotation = out.rotations[base + parent];
        out.positions[base + j] =
            out.positions[base + parent] + rotate(parent_rotation, local_translation);
        out.rotations[base + j] = parent_rotation * local_rotation;
      }
    }
  }
  return out;
}

GlobalPoses forward_kinematics(const Clip& clip) {
  return forward_kinematics(*clip.skeleton, decode_poses(clip));
}

}  // namespace motionstyle
