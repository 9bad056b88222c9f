// The bundled engine, loaded once for all stylize tests, and measurements of its output.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/metrics/contact_metrics.h"
#include "core/metrics/trajectory_error.h"
#include "core/motion/analysis.h"
#include "core/motion/windows.h"
#include "core/stylize/stylizer.h"
#include "test_support.h"

namespace motionstyle::testing {

inline const Stylizer& bundled_stylizer() {
  static const std::shared_ptr<const Stylizer> kStylizer = [] {
    auto s = Stylizer::Load(source_path("models/default"));
    if (!s.ok()) throw std::runtime_error(s.message());
    return s.value();
  }();
  return *kStylizer;
}

inline MotionInput sample_input(const std::string& name) { return {load_sample(name), {}}; }

inline ClipAnalysis analysed(const Clip& clip) {
  auto a = analyse_clip(clip);
  if (!a.ok()) throw std::runtime_error(a.message());
  return std::move(a).value();
}

// Largest joint displacement from the previous frame, per frame (frame 0: 0), cm.
inline std::vector<double> frame_jumps(const Clip& clip) {
  const GlobalPoses poses = forward_kinematics(clip);
  std::vector<double> jumps(poses.frames, 0.0);
  for (int f = 1; f < poses.frames; ++f) {
    for (int j = 0; j < poses.joints; ++j) {
      jumps[f] = std::max(jumps[f], length(poses.position(f, j) - poses.position(f - 1, j)));
    }
  }
  return jumps;
}

inline double percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  return values[static_cast<size_t>(p * (values.size() - 1))];
}

// Mean distance between the same joints of two clips of one skeleton, cm.
inline double mean_pose_distance(const Clip& a, const Clip& b) {
  const GlobalPoses pa = forward_kinematics(a), pb = forward_kinematics(b);
  double sum = 0;
  const int frames = std::min(pa.frames, pb.frames);
  for (int f = 0; f < frames; ++f)
    for (int j = 0; j < pa.joints; ++j) sum += length(pa.position(f, j) - pb.position(f, j));
  return sum / (static_cast<double>(frames) * pa.joints);
}

// The largest difference between two clips' poses, over frames and joints: joint position (cm)
// and global rotation (degrees). With `only_joint_names_containing`, over those joints alone.
struct LargestPoseDifference {
  double cm = 0, degrees = 0;
};
inline LargestPoseDifference largest_pose_difference(const Clip& a, const Clip& b,
                                                     const std::vector<std::string>& only_joint_names_containing = {}) {
  const GlobalPoses pa = forward_kinematics(a), pb = forward_kinematics(b);
  const auto counted = [&](int j) {
    if (only_joint_names_containing.empty()) return true;
    const std::string& name = a.skeleton->joint(j).name;
    return std::any_of(only_joint_names_containing.begin(), only_joint_names_containing.end(),
                       [&](const std::string& part) { return name.find(part) != std::string::npos; });
  };
  LargestPoseDifference largest;
  const int frames = std::min(pa.frames, pb.frames);
  for (int f = 0; f < frames; ++f) {
    for (int j = 0; j < pa.joints; ++j) {
      if (!counted(j)) continue;
      largest.cm = std::max(largest.cm, length(pa.position(f, j) - pb.position(f, j)));
      const double cosine = std::min(1.0, std::abs(dot(pa.rotation(f, j), pb.rotation(f, j))));
      largest.degrees = std::max(largest.degrees, 2.0 * std::acos(cosine) * 180.0 / M_PI);
    }
  }
  return largest;
}

}  // namespace motionstyle::testing
