// Paths to the real fixtures the tests run on, and small helpers shared by the tests.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/motion/bvh.h"

namespace motionstyle::testing {

inline std::string source_path(const std::string& relative) {
  return std::string(MOTIONSTYLE_SOURCE_DIR) + "/" + relative;
}

inline std::string sample_path(const std::string& name) {
  return source_path("data/samples/" + name + ".bvh");
}

// Every sample clip's name (without .bvh).
inline const std::vector<std::string>& sample_names() {
  static const std::vector<std::string> kNames = {
      "dataset-2_walk_normal_001",           "dataset-2_walk_elderly_002",
      "dataset-2_walk_youthful_007",         "dataset-2_walk_masculine_003",
      "dataset-2_run_active_003",            "dataset-2_run_elderly_004",
      "dataset-2_walk-turn-left_exhausted_004", "dataset-2_walk-turn-right_feminine_002",
      "dataset-2_wave-both-hands_feminine_005", "dataset-2_raise-up-left-hand_masculine_001"};
  return kNames;
}

// A folder of this test process's own under the system temp folder. ctest runs the tests in
// parallel processes, so fixed names directly in /tmp would collide between them.
inline std::string scratch_dir() {
  static const std::string kDir = [] {
    const auto dir = std::filesystem::temp_directory_path() / ("motionstyle_test_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    return dir.string();
  }();
  return kDir;
}

// Reads a sample clip; fails the calling test if it does not parse.
inline Clip load_sample(const std::string& name) {
  auto clip = read_bvh_file(sample_path(name));
  if (!clip.ok()) throw std::runtime_error(clip.message());
  return std::move(clip).value();
}

// A game's walk loop made from a real walk: one stride, its last frame the first again, moved on
// by the stride (as game loops are cut); `in_place` takes the stride out of the hips' path.
inline Clip game_walk_loop(bool in_place) {
  const Clip walk = load_sample("dataset-2_walk_normal_001");
  const int start = 60, end = 93;  // One stride: the pose comes back within 1.5 cm (loop_test.cpp).
  Clip loop = walk;
  loop.frames = end - start + 1;
  loop.values.assign(walk.frame(start), walk.frame(end + 1));
  const Skeleton::Joint& hips = walk.skeleton->joint(walk.skeleton->find("Hips"));
  std::copy_n(loop.frame(0), loop.stride(), loop.frame(loop.frames - 1));
  const double travel[3] = {walk.frame(end)[hips.first_channel] - walk.frame(start)[hips.first_channel], 0,
                            walk.frame(end)[hips.first_channel + 2] - walk.frame(start)[hips.first_channel + 2]};
  for (int f = 0; f < loop.frames; ++f) {
    const double t = static_cast<double>(f) / (loop.frames - 1);
    for (int c : {0, 2}) {
      if (f == loop.frames - 1) loop.frame(f)[hips.first_channel + c] += travel[c];
      if (in_place) loop.frame(f)[hips.first_channel + c] -= travel[c] * t;
    }
  }
  return loop;
}

// A real walk as an in-place export has it: the hips' mean travel over the clip taken out, so
// that the body walks on the spot and its planted feet slide backward (treadmill.h).
inline Clip on_treadmill(const Clip& walk) {
  Clip out = walk;
  const Skeleton::Joint& hips = walk.skeleton->joint(walk.skeleton->find("Hips"));
  const double* first = walk.frame(0);
  const double* last = walk.frame(walk.frames - 1);
  for (int f = 0; f < walk.frames; ++f) {
    const double t = static_cast<double>(f) / (walk.frames - 1);
    for (int c : {0, 2}) {
      out.frame(f)[hips.first_channel + c] -= (last[hips.first_channel + c] - first[hips.first_channel + c]) * t;
    }
  }
  return out;
}

}  // namespace motionstyle::testing
