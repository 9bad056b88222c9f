#include "core/motion/skeleton.h"

#include <algorithm>
#include <functional>
#include <set>

namespace motionstyle {
namespace {

constexpr std::string_view kChannelNames[] = {"Xposition", "Yposition", "Zposition",
                                              "Xrotation", "Yrotation", "Zrotation"};

bool is_rotation(Channel c) { return c >= Channel::kXrotation; }
int axis_of(Channel c) { return static_cast<int>(c) % 3; }

Status validate_channels(const RawJoint& joint) {
  std::set<Channel> seen;
  int positions = 0, rotations = 0;
  for (Channel c : joint.channels) {
    if (!seen.insert(c).second) {
      return Status::Error("joint " + joint.name + " lists channel " +
                           std::string(channel_name(c)) + " twice");
    }
    (is_rotation(c) ? rotations : positions) += 1;
  }
  if (positions != 0 && positions != 3) {
    return Status::Error("joint " + joint.name + " has " + std::to_string(positions) +
                         " position channels; expected 0 or 3");
  }
  if (rotations != 0 && rotations != 3) {
    return Status::Error("joint " + joint.name + " has " + std::to_string(rotations) +
                         " rotation channels; expected 0 or 3");
  }
  return Status::Ok();
}

}  // namespace

std::string_view channel_name(Channel channel) { return kChannelNames[static_cast<int>(channel)]; }

std::optional<Channel> channel_from_name(std::string_view name) {
  for (int i = 0; i < 6; ++i) {
    if (kChannelNames[i] == name) return static_cast<Channel>(i);
  }
  return std::nullopt;
}

Status RawSkeleton::Validate() const {
  if (joints.empty()) return Status::Error("the skeleton has no joints");
  std::set<std::string_view> names;
  for (size_t i = 0; i < joints.size(); ++i) {
    const RawJoint& joint = joints[i];
    if (joint.name.empty()) return Status::Error("joint " + std::to_string(i) + " has no name");
    if (!names.insert(joint.name).second) {
      return Status::Error("joint name " + joint.name + " is used twice");
    }
    if (joint.parent < -1 || joint.parent >= static_cast<int>(joints.size()) ||
        joint.parent == static_cast<int>(i)) {
      return Status::Error("joint " + joint.name + " has an invalid parent");
    }
    if (Status s = validate_channels(joint); !s.ok()) return s;
  }
  // Every parent chain must reach a root within joints.size() steps, or there is a cycle.
  for (const RawJoint& joint : joints) {
    int steps = 0;
    for (int p = joint.parent; p != -1; p = joints[p].parent) {
      if (++steps > static_cast<int>(joints.size())) {
        return Status::Error("joint " + joint.name + " is part of a parent cycle");
      }
    }
  }
  return Status::Ok();
}

Result<Skeleton> Skeleton::Build(const RawSkeleton& raw) {
  if (Status s = raw.Validate(); !s.ok()) return s;
  std::vector<std::vector<int>> children(raw.joints.size());
  std::vector<int> roots;
  for (size_t i = 0; i < raw.joints.size(); ++i) {
    const int parent = raw.joints[i].parent;
    (parent == -1 ? roots : children[parent]).push_back(static_cast<int>(i));
  }

  Skeleton skeleton;
  std::vector<int> new_index(raw.joints.size(), -1);
  std::function<void(int)> visit = [&](int raw_index) {
    const RawJoint& r = raw.joints[raw_index];
    Joint joint;
    joint.name = r.name;
    joint.parent = r.parent == -1 ? -1 : new_index[r.parent];
    joint.offset = r.offset;
    joint.channels = r.channels;
    joint.first_channel = skeleton.channel_count_;
    joint.has_position_channels = false;
    joint.end_site = r.end_site;
    std::vector<int> rotation_axes_seen;
    for (Channel c : r.channels) {
      if (is_rotation(c)) {
        rotation_axes_seen.push_back(axis_of(c));
      } else {
        joint.has_position_channels = true;
      }
    }
    if (rotation_axes_seen.size() == 3) {
      joint.order = rotation_order_from_axes(rotation_axes_seen[0], rotation_axes_seen[1],
                                             rotation_axes_seen[2]);
    }
    skeleton.channel_count_ += static_cast<int>(r.channels.size());
    new_index[raw_index] = skeleton.joint_count();
    skeleton.index_by_name_.emplace(joint.name, skeleton.joint_count());
    skeleton.joints_.push_back(std::move(joint));
    for (int child : children[raw_index]) visit(child);
  };
  for (int root : roots) visit(root);
  return skeleton;
}

int Skeleton::find(std::string_view name) const {
  const auto it = index_by_name_.find(name);
  return it == index_by_name_.end() ? -1 : it->second;
}

std::vector<int> Skeleton::children(int index) const {
  std::vector<int> out;
  for (int j = index + 1; j < joint_count(); ++j) {
    if (joints_[j].parent == index) out.push_back(j);
  }
  return out;
}

RawSkeleton Skeleton::ToRaw() const {
  RawSkeleton raw;
  for (const Joint& j : joints_) raw.joints.push_back({j.name, j.parent, j.offset, j.channels, j.end_site});
  return raw;
}

std::string_view JointNameMap::user_name(std::string_view model_name) const {
  const auto it = model_to_user_.find(model_name);
  return it == model_to_user_.end() ? model_name : std::string_view(it->second);
}

const std::vector<std::string>& model_joint_names() {
  static const std::vector<std::string> kNames = {
      "joint_Root", "Hips",       "Spine",      "Chest",      "Neck",       "Head",
      "Shoulder_L", "UpperArm_L", "LowerArm_L", "Hand_L",     "Shoulder_R", "UpperArm_R",
      "LowerArm_R", "Hand_R",     "UpperLeg_L", "LowerLeg_L", "Foot_L",     "Toes_L",
      "UpperLeg_R", "LowerLeg_R", "Foot_R",     "Toes_R"};
  return kNames;
}

Result<std::vector<int>> resolve_joints(const Skeleton& skeleton,
                                        const std::vector<std::string>& required,
                                        const JointNameMap& names) {
  std::vector<int> indices;
  std::string missing;
  for (const std::string& model_name : required) {
    const std::string_view user_name = names.user_name(model_name);
    const int index = skeleton.find(user_name);
    if (index < 0) {
      if (!missing.empty()) missing += ", ";
      missing += std::string(user_name);
    }
    indices.push_back(index);
  }
  if (!missing.empty()) return Status::Error("missing joints: " + missing);
  return indices;
}

Result<double> hip_height(const Skeleton& skeleton, const JointNameMap& names) {
  auto legs = resolve_joints(
      skeleton, {"UpperLeg_L", "LowerLeg_L", "Foot_L", "UpperLeg_R", "LowerLeg_R", "Foot_R"},
      names);
  if (!legs.ok()) return legs.status();
  const std::vector<int>& j = legs.value();
  const double left = length(skeleton.joint(j[1]).offset) + length(skeleton.joint(j[2]).offset);
  const double right = length(skeleton.joint(j[4]).offset) + length(skeleton.joint(j[5]).offset);
  return 0.5 * (left + right);
}

}  // namespace motionstyle
