#include "core/motion/channel_layout.h"

#include "core/motion/kinematics.h"

namespace motionstyle {

std::string_view channel_layout_name(ChannelLayout layout) {
  return layout == ChannelLayout::kRotations ? "rotations" : "input";
}

std::optional<ChannelLayout> channel_layout_from_name(std::string_view name) {
  if (name == "input") return ChannelLayout::kInput;
  if (name == "rotations") return ChannelLayout::kRotations;
  return std::nullopt;
}

Clip with_rotation_channels(const Clip& clip) {
  const Skeleton& skeleton = *clip.skeleton;
  RawSkeleton raw = skeleton.ToRaw();
  for (RawJoint& joint : raw.joints) {
    const bool root = joint.parent < 0;
    std::vector<Channel> channels;
    if (root) channels = {Channel::kXposition, Channel::kYposition, Channel::kZposition};
    bool has_rotation = false;
    for (Channel c : joint.channels) {
      if (c >= Channel::kXrotation) {
        channels.push_back(c);
        has_rotation = true;
      }
    }
    // A joint without rotation channels (rare) gets them, in the common ZXY order, so that a
    // joint whose rotation came from a moving position keeps its pose.
    if (!has_rotation) channels.insert(channels.end(), {Channel::kZrotation, Channel::kXrotation, Channel::kYrotation});
    joint.channels = channels;
    if (root) joint.offset = {};
  }
  auto layout = std::make_shared<const Skeleton>(Skeleton::Build(raw).value());

  // Every joint below a root sits at its OFFSET; a root takes the world place that keeps its
  // first moving child (the Hips under a static joint_Root) where it was.
  PoseSequence poses = decode_poses(clip);
  const GlobalPoses world = forward_kinematics(skeleton, poses);
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const Skeleton::Joint& joint = skeleton.joint(j);
    if (joint.parent >= 0) {
      for (int f = 0; f < poses.frames; ++f) poses.translation(f, j) = joint.offset;
      continue;
    }
    int moving_child = -1;
    for (int child : skeleton.children(j)) {
      if (skeleton.joint(child).has_position_channels) {
        moving_child = child;
        break;
      }
    }
    for (int f = 0; f < poses.frames; ++f) {
      poses.translation(f, j) =
          moving_child < 0 ? world.position(f, j)
                           : world.position(f, moving_child) - rotate(world.rotation(f, j), skeleton.joint(moving_child).offset);
    }
  }
  return encode_poses(std::move(layout), poses);
}

}  // namespace motionstyle
