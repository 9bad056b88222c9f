// Reading and writing BVH motion capture files.
#pragma once

#include <string>
#include <string_view>

#include "core/motion/clip.h"
#include "core/motion/status.h"

namespace motionstyle {

// The largest magnitude of any number in a motion (offsets in cm, channels in cm or degrees):
// a kilometre or a million degrees is no pose, and such values overflow the kinematics. The
// BVH reader and the JSON-array form both refuse what lies beyond.
constexpr double kBvhMaxMagnitude = 1e6;

// Limits that keep a hostile or broken file from exhausting memory.
struct BvhLimits {
  int max_joints = 1024;            // More is not a character.
  int max_frames = 10 * 60 * 120;   // Ten minutes at 120 fps.
  long max_values = 16'000'000;     // frames x channels (128 MB of doubles).
};

// Parses BVH text: any hierarchy, End Sites, 0/3/6 channels per joint in any order, every Euler
// order. On failure nothing is returned and the message names the line and the reason, e.g.
// "line 140: frame 5 has 131 values, expected 132".
Result<Clip> parse_bvh(std::string_view text, const BvhLimits& limits = {});
Result<Clip> read_bvh_file(const std::string& path, const BvhLimits& limits = {});

// BVH text reproducing the clip's hierarchy, offsets, channel layout and order; channel values
// with `decimals` decimals (6: within 5e-7 of the clip's).
std::string format_bvh(const Clip& clip, int decimals = 6);
// Writes to `path` through a temporary file and a rename, so a reader never sees half a file.
Status write_bvh_file(const std::string& path, const Clip& clip, int decimals = 6);

}  // namespace motionstyle
