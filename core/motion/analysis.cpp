#include "core/motion/analysis.h"

#include "core/motion/resample.h"
#include "core/motion/treadmill.h"

namespace motionstyle {

Result<GlobalPoses> model_view_poses(const Clip& clip, const JointNameMap& names, double position_scale,
                                     const RigProportions* model_proportions, const RestPoseRetarget* retarget) {
  GlobalPoses poses = forward_kinematics(clip);
  const bool turned = retarget && !retarget->identity;
  if (turned) {
    auto joints = resolve_joints(*clip.skeleton, feature_joint_names(), names);
    if (!joints.ok()) return joints.status();
    for (int f = 0; f < poses.frames; ++f) {
      for (size_t s = 0; s < joints.value().size(); ++s) {
        Quat& rotation = poses.rotations[static_cast<size_t>(f) * poses.joints + joints.value()[s]];
        rotation = normalized(rotation * retarget->to_model[s]);
      }
    }
  }
  if (position_scale != 1.0) {
    for (Vec3& p : poses.positions) p = p * position_scale;
  }
  if (model_proportions) {
    Status moved = move_onto_proportions(&poses, *clip.skeleton, names, position_scale, *model_proportions, turned);
    if (!moved.ok()) return moved;
  }
  return poses;
}

Result<ClipAnalysis> analyse_clip(const Clip& clip, const JointNameMap& names,
                                  const ContactThresholds& thresholds, double position_scale,
                                  const RigProportions* model_proportions,
                                  const RestPoseRetarget* retarget) {
  auto feature_joints = resolve_joints(*clip.skeleton, feature_joint_names(), names);
  if (!feature_joints.ok()) return feature_joints.status();
  auto body = BodyJoints::Resolve(*clip.skeleton, names);
  if (!body.ok()) return body.status();

  ClipAnalysis a;
  a.source_frame_time = clip.frame_time;
  a.source_frames = clip.frames;
  a.clip = resample(clip, kModelFrameTime);
  a.body = body.value();
  auto poses = model_view_poses(a.clip, names, position_scale, model_proportions, retarget);
  if (!poses.ok()) return poses.status();
  a.poses = std::move(poses).value();
  if (const auto belt = walk_off_treadmill(&a.poses, a.body, a.clip.frame_time)) {
    a.treadmill_belt = *belt * a.clip.frame_time;
  }
  a.root = compute_root_trajectory(a.poses, a.body, a.clip.frame_time);
  a.hip = compute_hip_velocity(a.poses, a.body, a.root);
  a.contacts = detect_contacts(a.poses, a.body, a.clip.frame_time, thresholds);
  a.features = compute_pose_features(a.poses, a.root, feature_joints.value());
  return a;
}

}  // namespace motionstyle
