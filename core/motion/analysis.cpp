#include "core/motion/analysis.h"

#include "core/motion/resample.h"

namespace motionstyle {

Result<ClipAnalysis> analyse_clip(const Clip& clip, const JointNameMap& names,
                                  const ContactThresholds& thresholds, double position_scale,
                                  const RigProportions* model_proportions) {
  auto feature_joints = resolve_joints(*clip.skeleton, feature_joint_names(), names);
  if (!feature_joints.ok()) return feature_joints.status();
  auto body = BodyJoints::Resolve(*clip.skeleton, names);
  if (!body.ok()) return body.status();

  ClipAnalysis a;
  a.source_frame_time = clip.frame_time;
  a.source_frames = clip.frames;
  a.clip = resample(clip, kModelFrameTime);
  a.body = body.value();
  a.poses = forward_kinematics(a.clip);
  if (position_scale != 1.0) {
    for (Vec3& p : a.poses.positions) p = p * position_scale;
  }
  if (model_proportions) {
    Status moved = move_onto_proportions(&a.poses, *a.clip.skeleton, names, position_scale, *model_proportions);
    if (!moved.ok()) return moved;
  }
  a.root = compute_root_trajectory(a.poses, a.body, a.clip.frame_time);
  a.hip = compute_hip_velocity(a.poses, a.body, a.root);
  a.contacts = detect_contacts(a.poses, a.body, a.clip.frame_time, thresholds);
  a.features = compute_pose_features(a.poses, a.root, feature_joints.value());
  return a;
}

}  // namespace motionstyle
