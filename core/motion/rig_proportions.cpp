#include "core/motion/rig_proportions.h"

#include <algorithm>

#include "core/motion/features.h"

namespace motionstyle {
namespace {

// Below this (cm) a bone is taken to have no length, and is not stretched.
constexpr double kShortestBone = 1e-6;

std::vector<Vec3> rest_positions(const Skeleton& skeleton) {
  // The rest pose has no rotation: a joint's place is the sum of the offsets above it.
  std::vector<Vec3> rest(skeleton.joint_count());
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const int parent = skeleton.joint(j).parent;
    rest[j] = (parent >= 0 ? rest[parent] : Vec3{}) + skeleton.joint(j).offset;
  }
  return rest;
}

}  // namespace

Result<RigProportions> rig_proportions(const Skeleton& skeleton, const JointNameMap& names) {
  auto joints = resolve_joints(skeleton, feature_joint_names(), names);
  if (!joints.ok()) return joints.status();
  auto legs = hip_height(skeleton, names);
  if (!legs.ok()) return legs.status();
  std::vector<int> slot_of_joint(skeleton.joint_count(), -1);
  for (size_t s = 0; s < joints.value().size(); ++s) slot_of_joint[joints.value()[s]] = static_cast<int>(s);

  const std::vector<Vec3> rest = rest_positions(skeleton);
  RigProportions out;
  out.hip_height = legs.value();
  for (const int joint : joints.value()) {
    int ancestor = skeleton.joint(joint).parent;
    while (ancestor >= 0 && slot_of_joint[ancestor] < 0) ancestor = skeleton.joint(ancestor).parent;
    out.parent_slot.push_back(ancestor >= 0 ? slot_of_joint[ancestor] : -1);
    out.length.push_back(ancestor >= 0 ? length(rest[joint] - rest[ancestor]) : 0.0);
  }
  return out;
}

void relay_on_proportions(GlobalPoses* poses, const Skeleton& skeleton, const std::vector<int>& feature_joints,
                          const RigProportions& own, double position_scale, const RigProportions& model) {
  std::vector<int> slot_of_joint(skeleton.joint_count(), -1);
  for (size_t s = 0; s < feature_joints.size(); ++s) slot_of_joint[feature_joints[s]] = static_cast<int>(s);
  std::vector<double> stretch(feature_joints.size(), 1.0);
  for (size_t s = 0; s < feature_joints.size(); ++s) {
    const double own_length = own.length[s] * position_scale;
    // A rig whose joints hang differently (a shoulder on the neck) keeps that bone as it is.
    const bool same_bone = own.parent_slot[s] == model.parent_slot[s];
    if (same_bone && own_length > kShortestBone && model.length[s] > kShortestBone) stretch[s] = model.length[s] / own_length;
  }

  // The capture's own rig: nothing to move.
  if (std::all_of(stretch.begin(), stretch.end(), [](double s) { return s == 1.0; })) return;

  const int joints = poses->joints;
  std::vector<Vec3> before(joints);
  for (int f = 0; f < poses->frames; ++f) {
    Vec3* p = poses->positions.data() + static_cast<size_t>(f) * joints;
    std::copy(p, p + joints, before.begin());
    // Parents come first, so every ancestor is already in its new place.
    for (int j = 0; j < joints; ++j) {
      const int slot = slot_of_joint[j];
      const int parent = skeleton.joint(j).parent;
      if (slot >= 0 && own.parent_slot[slot] >= 0) {
        const int ancestor = feature_joints[own.parent_slot[slot]];
        p[j] = p[ancestor] + (before[j] - before[ancestor]) * stretch[slot];
      } else if (parent >= 0) {
        p[j] = before[j] + (p[parent] - before[parent]);
      }
    }
  }
}

Status move_onto_proportions(GlobalPoses* poses, const Skeleton& skeleton, const JointNameMap& names,
                             double position_scale, const RigProportions& model) {
  auto own = rig_proportions(skeleton, names);
  if (!own.ok()) return own.status();
  auto feature_joints = resolve_joints(skeleton, feature_joint_names(), names);
  if (!feature_joints.ok()) return feature_joints.status();
  relay_on_proportions(poses, skeleton, feature_joints.value(), own.value(), position_scale, model);
  return Status::Ok();
}

}  // namespace motionstyle
