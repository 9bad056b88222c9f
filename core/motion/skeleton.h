// Skeletons: a mutable raw description as read from a file, and the immutable runtime form.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/motion/math.h"
#include "core/motion/rotation.h"
#include "core/motion/status.h"

namespace motionstyle {

// One animated degree of freedom of a joint, as named in a BVH CHANNELS line.
enum class Channel { kXposition, kYposition, kZposition, kXrotation, kYrotation, kZrotation };

std::string_view channel_name(Channel channel);
std::optional<Channel> channel_from_name(std::string_view name);

// A joint as described by a file; nothing is checked until RawSkeleton::Validate().
struct RawJoint {
  std::string name;               // Unique within the skeleton.
  int parent = -1;                // Index into RawSkeleton::joints, or -1 for a root.
  Vec3 offset;                    // Rest translation from the parent, in the parent's frame.
  std::vector<Channel> channels;  // Animated channels, in file order.
  std::optional<Vec3> end_site;   // Offset of the BVH "End Site" below this joint, if any.
};

// A skeleton under construction: joints in any order, freely editable.
struct RawSkeleton {
  std::vector<RawJoint> joints;

  // Checks names are unique and non-empty, parents exist and form no cycle, and each joint has
  // 0 or 3 position channels, 0 or 3 rotation channels, none repeated.
  Status Validate() const;
};

// Immutable runtime skeleton: joints stored parent-before-child in depth-first order, so
// forward kinematics is one forward loop. Shared read-only between threads.
class Skeleton {
 public:
  struct Joint {
    std::string name;
    int parent;                          // -1 for a root; always less than this joint's index.
    Vec3 offset;                         // Rest translation in the parent's frame.
    std::vector<Channel> channels;       // In file order.
    int first_channel;                   // Index of this joint's first value in a frame row.
    std::optional<RotationOrder> order;  // Set when the joint has rotation channels.
    bool has_position_channels;
    std::optional<Vec3> end_site;
  };

  // Validates `raw` and reorders it depth-first (a BVH file's order is kept as it is).
  static Result<Skeleton> Build(const RawSkeleton& raw);

  int joint_count() const { return static_cast<int>(joints_.size()); }
  int channel_count() const { return channel_count_; }
  const Joint& joint(int index) const { return joints_[index]; }
  const std::vector<Joint>& joints() const { return joints_; }

  // Index of the joint called `name`, or -1.
  int find(std::string_view name) const;
  // Indices of each joint's children, in order.
  std::vector<int> children(int index) const;
  // The editable description this was built from, in this skeleton's order: a skeleton is
  // changed by editing it and building again.
  RawSkeleton ToRaw() const;

 private:
  std::vector<Joint> joints_;
  std::map<std::string, int, std::less<>> index_by_name_;
  int channel_count_ = 0;
};

// The joints a model needs, and a user's renaming of their own rig's joints onto them.
class JointNameMap {
 public:
  JointNameMap() = default;
  // `model_to_user`: model joint name -> the name that joint has in the user's skeleton.
  explicit JointNameMap(std::map<std::string, std::string> model_to_user)
      : model_to_user_(model_to_user.begin(), model_to_user.end()) {}

  // The name to look up in the user's skeleton for the model joint `model_name`.
  std::string_view user_name(std::string_view model_name) const;

 private:
  std::map<std::string, std::string, std::less<>> model_to_user_;
};

// The 22 joints of the model skeleton (Bandai-Namco dataset 2), parents before children.
const std::vector<std::string>& model_joint_names();

// For each of `required` joint names, its index in `skeleton` under `names`; fails listing every
// missing joint, e.g. "missing joints: Toes_L, Toes_R".
Result<std::vector<int>> resolve_joints(const Skeleton& skeleton,
                                        const std::vector<std::string>& required,
                                        const JointNameMap& names = {});

// The straight-leg hip height: bone lengths from the hip joint to the ankle, averaged over both
// legs (cm). Used to scale between rigs of different proportions.
Result<double> hip_height(const Skeleton& skeleton, const JointNameMap& names = {});

}  // namespace motionstyle
