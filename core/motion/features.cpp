#include "core/motion/features.h"

#include <algorithm>
#include <cmath>

#include "core/motion/rotation.h"

namespace motionstyle {

const std::vector<std::string>& feature_joint_names() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> names = model_joint_names();
    names.erase(names.begin());  // joint_Root
    return names;
  }();
  return kNames;
}

int feature_slot(const std::string& name) {
  const auto& names = feature_joint_names();
  return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
}

bool is_leg_joint(const std::string& name) {
  for (const char* part : {"UpperLeg", "LowerLeg", "Foot", "Toes"}) {
    if (name.rfind(part, 0) == 0) return true;
  }
  return false;
}

PoseFeatures compute_pose_features(const GlobalPoses& poses, const RootTrajectory& root,
                                   const std::vector<int>& joints) {
  PoseFeatures out;
  out.frames = poses.frames;
  out.dimension = static_cast<int>(joints.size()) * kFeaturesPerJoint;
  out.values.resize(static_cast<size_t>(out.frames) * out.dimension);
  for (int f = 0; f < poses.frames; ++f) {
    const Quat to_local = conjugate(root.rotation(f));
    float* row = out.values.data() + static_cast<size_t>(f) * out.dimension;
    const int previous = f > 0 ? f - 1 : 0;
    const int current = f > 0 ? f : std::min(1, poses.frames - 1);
    for (size_t k = 0; k < joints.size(); ++k) {
      const int j = joints[k];
      float* v = row + k * kFeaturesPerJoint;
      const Vec3 position = rotate(to_local, poses.position(f, j) - root.positions[f]);
      const auto six_d = six_d_from_matrix(matrix_from_quat(to_local * poses.rotation(f, j)));
      const Vec3 velocity = rotate(
          to_local, poses.position(current, j) - poses.position(previous, j));
      v[0] = static_cast<float>(position.x);
      v[1] = static_cast<float>(position.y);
      v[2] = static_cast<float>(position.z);
      for (int i = 0; i < 6; ++i) v[3 + i] = static_cast<float>(six_d[i]);
      v[9] = static_cast<float>(velocity.x);
      v[10] = static_cast<float>(velocity.y);
      v[11] = static_cast<float>(velocity.z);
    }
  }
  return out;
}

FootJoints foot_joints_from_features(const float* features, int frames) {
  const auto& names = feature_joint_names();
  const auto slot = [&](const char* name) {
    return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  const int slots[4] = {slot("Foot_L"), slot("Toes_L"), slot("Foot_R"), slot("Toes_R")};
  const int dimension = static_cast<int>(names.size()) * kFeaturesPerJoint;
  FootJoints feet;
  for (int k = 0; k < 4; ++k) {
    feet.height[k].resize(frames);
    feet.speed[k].resize(frames);
    for (int f = 0; f < frames; ++f) {
      // Local y is the height above the ground (the root is on it); velocity is in cm/frame.
      const float* v = features + static_cast<size_t>(f) * dimension + slots[k] * kFeaturesPerJoint;
      feet.height[k][f] = v[1];
      feet.speed[k][f] = std::sqrt(double(v[9]) * v[9] + double(v[10]) * v[10] + double(v[11]) * v[11]);
    }
  }
  return feet;
}

void NormalizationStats::accumulate(const float* values, int frames, int dimension) {
  if (sum_.empty()) {
    sum_.assign(dimension, 0.0);
    sum_squares_.assign(dimension, 0.0);
  }
  for (int f = 0; f < frames; ++f) {
    const float* row = values + static_cast<size_t>(f) * dimension;
    for (int d = 0; d < dimension; ++d) {
      sum_[d] += row[d];
      sum_squares_[d] += static_cast<double>(row[d]) * row[d];
    }
  }
  count_ += frames;
}

void NormalizationStats::finalize(float min_std) {
  const size_t n = sum_.size();
  mean_.assign(n, 0.f);
  std_.assign(n, 1.f);
  if (count_ == 0) return;
  for (size_t d = 0; d < n; ++d) {
    const double mean = sum_[d] / count_;
    const double variance = std::max(0.0, sum_squares_[d] / count_ - mean * mean);
    mean_[d] = static_cast<float>(mean);
    std_[d] = std::max(min_std, static_cast<float>(std::sqrt(variance)));
  }
}

void NormalizationStats::normalize(float* values, int frames) const {
  const int n = dimension();
  for (int f = 0; f < frames; ++f) {
    float* row = values + static_cast<size_t>(f) * n;
    for (int d = 0; d < n; ++d) row[d] = (row[d] - mean_[d]) / std_[d];
  }
}

void NormalizationStats::denormalize(float* values, int frames) const {
  const int n = dimension();
  for (int f = 0; f < frames; ++f) {
    float* row = values + static_cast<size_t>(f) * n;
    for (int d = 0; d < n; ++d) row[d] = row[d] * std_[d] + mean_[d];
  }
}

}  // namespace motionstyle
