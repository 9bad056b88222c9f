#include "core/stylize/resampled_legs.h"

#include <algorithm>
#include <cmath>

#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"
#include "core/stylize/foot_lock.h"

namespace motionstyle {

void keep_ankle_paths_between_frames(const Clip& model_rate, const BodyJoints& body, Clip* resampled) {
  if (model_rate.frames < 2 || resampled->frames < 1) return;
  const Skeleton& skeleton = *resampled->skeleton;
  const GlobalPoses model = forward_kinematics(model_rate);
  PoseSequence poses = decode_poses(*resampled);
  const GlobalPoses world = forward_kinematics(skeleton, poses);
  const double model_frames_per_frame = resampled->frame_time / model_rate.frame_time;
  for (const auto& [thigh, ankle] : {std::pair{body.upper_leg_left, body.ankle_left},
                                     std::pair{body.upper_leg_right, body.ankle_right}}) {
    if (thigh < 0 || ankle < 0) continue;
    const int knee = skeleton.joint(ankle).parent;
    if (knee < 0 || skeleton.joint(knee).parent != thigh) continue;
    const int above = skeleton.joint(thigh).parent;
    for (int f = 0; f < resampled->frames; ++f) {
      const double at = std::min(f * model_frames_per_frame, static_cast<double>(model_rate.frames - 1));
      const int before = static_cast<int>(at), after = std::min(before + 1, model_rate.frames - 1);
      const double u = at - before;
      const Vec3 target = model.position(before, ankle) * (1 - u) + model.position(after, ankle) * u;
      const Vec3 hip = world.position(f, thigh), knee_at = world.position(f, knee), ankle_at = world.position(f, ankle);
      const double thigh_length = length(knee_at - hip), shin_length = length(ankle_at - knee_at);
      const Vec3 new_knee = two_bone_knee(hip, target, knee_at, thigh_length, shin_length);
      const Quat thigh_turn = rotation_between(knee_at - hip, new_knee - hip);
      const Quat thigh_world = normalized(thigh_turn * world.rotation(f, thigh));
      const Vec3 shin = rotate(thigh_turn, ankle_at - knee_at);
      const Quat knee_world = normalized(rotation_between(shin, target - new_knee) * thigh_turn * world.rotation(f, knee));
      const Quat parent_world = above < 0 ? Quat::Identity() : world.rotation(f, above);
      poses.rotation(f, thigh) = normalized(conjugate(parent_world) * thigh_world);
      poses.rotation(f, knee) = normalized(conjugate(thigh_world) * knee_world);
      poses.rotation(f, ankle) = normalized(conjugate(knee_world) * world.rotation(f, ankle));
    }
  }
  *resampled = encode_poses(resampled->skeleton, poses, resampled->frame(0));
}

}  // namespace motionstyle
