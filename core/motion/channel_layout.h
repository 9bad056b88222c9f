// The channel layout of an answer's BVH: the input's, or rotations only below the root.
#pragma once

#include <optional>
#include <string_view>

#include "core/motion/clip.h"

namespace motionstyle {

// kInput: every joint keeps the channels it came with (the capture's six on every joint).
// kRotations: the root keeps its position and rotation channels, every other joint only its
// rotations, so that readers which add OFFSET to position channels (three.js's BVHLoader) see
// the rig's bone lengths.
enum class ChannelLayout { kInput, kRotations };

std::string_view channel_layout_name(ChannelLayout layout);  // "input", "rotations"
std::optional<ChannelLayout> channel_layout_from_name(std::string_view name);

// The same motion with position channels only on the roots. Joints below a root that carried
// moving positions (the Hips under a static joint_Root) hand their motion to the root, whose
// OFFSET becomes zero so that "OFFSET + channel" and "channel replaces OFFSET" readers agree;
// every other joint sits at its OFFSET. World positions and rotations of every joint are kept
// (up to the positions of non-root joints whose channels differed from their OFFSET).
Clip with_rotation_channels(const Clip& clip);

}  // namespace motionstyle
