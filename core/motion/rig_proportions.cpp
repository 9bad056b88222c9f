#include "core/motion/rig_proportions.h"

#include <algorithm>

#include "core/motion/features.h"
#include "core/motion/rest_pose.h"

namespace motionstyle {
namespace {

// Below this (cm) a bone is taken to have no length, and is not stretched.
constexpr double kShortestBone = 1e-6;

}  // namespace

Result<RigProportions> rig_proportions(const Skeleton& skeleton, const JointNameMap& names) {
  auto joints = resolve_joints(skeleton, feature_joint_names(), names);
  if (!joints.ok()) return joints.status();
  auto legs = hip_height(skeleton, names);
  if (!legs.ok()) return legs.status();
  std::vector<int> slot_of_joint(skeleton.joint_count(), -1);
  for (size_t s = 0; s < joints.value().size(); ++s) slot_of_joint[joints.value()[s]] = static_cast<int>(s);

  const std::vector<Vec3> rest = zero_pose_positions(skeleton);
  RigProportions out;
  out.hip_height = legs.value();
  for (const int joint : joints.value()) {
    int ancestor = skeleton.joint(joint).parent;
    while (ancestor >= 0 && slot_of_joint[ancestor] < 0) ancestor = skeleton.joint(ancestor).parent;
    out.parent_slot.push_back(ancestor >= 0 ? slot_of_joint[ancestor] : -1);
    out.length.push_back(ancestor >= 0 ? length(rest[joint] - rest[ancestor]) : 0.0);
    out.offset.push_back(ancestor >= 0 ? rest[joint] - rest[ancestor] : Vec3{});
  }
  return out;
}

void relay_on_proportions(GlobalPoses* poses, const Skeleton& skeleton, const std::vector<int>& feature_joints,
                          const RigProportions& own, double position_scale, const RigProportions& model,
                          bool rotations_are_models) {
  std::vector<int> slot_of_joint(skeleton.joint_count(), -1);
  for (size_t s = 0; s < feature_joints.size(); ++s) slot_of_joint[feature_joints[s]] = static_cast<int>(s);
  std::vector<double> stretch(feature_joints.size(), 1.0);
  for (size_t s = 0; s < feature_joints.size(); ++s) {
    const double own_length = own.length[s] * position_scale;
    // A rig whose joints hang differently (a shoulder on the neck) keeps that bone as it is.
    const bool same_bone = own.parent_slot[s] == model.parent_slot[s];
    // On a rig of another rest pose (whose hips are built otherwise), the thighs hang from the
    // rig's own hip joints: moved, every foot would be off the place the rig puts it, and a
    // planted one out of its leg's reach.
    const bool thigh = rotations_are_models && feature_joint_names()[s].rfind("UpperLeg", 0) == 0;
    if (same_bone && !thigh && own_length > kShortestBone && model.length[s] > kShortestBone) {
      stretch[s] = model.length[s] / own_length;
    }
  }

  std::vector<bool> as_model(feature_joints.size(), false);
  if (rotations_are_models) {
    const auto& names = feature_joint_names();
    for (size_t s = 0; s < feature_joints.size(); ++s) {
      // The trunk and arms as the turned rotations put them: the body frame that turns the hips
      // and trunk (rest_pose.h) leaves a rig's own lean of its spine at rest (Rigify's, 15
      // degrees) out of the rotations, and positions along the rig's bones would read it as a
      // posture. The thighs too start where the capture's hips put them (a rig's hips wider
      // than the capture's would read as a wider stance; the answer's legs go back onto the
      // rig's own hip joints, reconstruct.h), and the legs hang from there along the rig's own
      // bones, which keep its feet on its floor.
      const bool leg = is_leg_joint(names[s]) && names[s].rfind("UpperLeg", 0) != 0;
      const bool no_length = own.length[s] * position_scale <= kShortestBone && model.length[s] > kShortestBone;
      as_model[s] = own.parent_slot[s] >= 0 && own.parent_slot[s] == model.parent_slot[s] && (!leg || no_length);
    }
  }
  // The capture's own rig: nothing to move.
  if (std::all_of(stretch.begin(), stretch.end(), [](double s) { return s == 1.0; }) &&
      std::none_of(as_model.begin(), as_model.end(), [](bool b) { return b; })) {
    return;
  }

  const int joints = poses->joints;
  std::vector<Vec3> before(joints);
  for (int f = 0; f < poses->frames; ++f) {
    Vec3* p = poses->positions.data() + static_cast<size_t>(f) * joints;
    std::copy(p, p + joints, before.begin());
    // Parents come first, so every ancestor is already in its new place.
    for (int j = 0; j < joints; ++j) {
      const int slot = slot_of_joint[j];
      const int parent = skeleton.joint(j).parent;
      if (slot >= 0 && as_model[slot]) {
        const int ancestor = feature_joints[own.parent_slot[slot]];
        p[j] = p[ancestor] + rotate(poses->rotations[static_cast<size_t>(f) * joints + ancestor], model.offset[slot]);
      } else if (slot >= 0 && own.parent_slot[slot] >= 0) {
        const int ancestor = feature_joints[own.parent_slot[slot]];
        p[j] = p[ancestor] + (before[j] - before[ancestor]) * stretch[slot];
      } else if (parent >= 0) {
        p[j] = before[j] + (p[parent] - before[parent]);
      }
    }
  }
}

Status move_onto_proportions(GlobalPoses* poses, const Skeleton& skeleton, const JointNameMap& names,
                             double position_scale, const RigProportions& model, bool rotations_are_models) {
  auto own = rig_proportions(skeleton, names);
  if (!own.ok()) return own.status();
  auto feature_joints = resolve_joints(skeleton, feature_joint_names(), names);
  if (!feature_joints.ok()) return feature_joints.status();
  relay_on_proportions(poses, skeleton, feature_joints.value(), own.value(), position_scale, model,
                       rotations_are_models);
  return Status::Ok();
}

}  // namespace motionstyle
