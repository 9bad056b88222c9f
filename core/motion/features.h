// Per-frame pose features in the character's local frame, and their normalisation.
#pragma once

#include <string>
#include <vector>

#include "core/motion/contacts.h"
#include "core/motion/kinematics.h"
#include "core/motion/local_frame.h"

namespace motionstyle {

// Values per joint and frame: local-frame position (3), 6D rotation (6), velocity (3).
constexpr int kFeaturesPerJoint = 12;

// The joints that carry features: every model joint except the static scene root
// (joint_Root), whose place is taken by the root trajectory.
const std::vector<std::string>& feature_joint_names();

// A feature joint's index in feature_joint_names() (its size for a name that is not one).
int feature_slot(const std::string& name);

// Whether a feature joint is one of a leg's: UpperLeg, LowerLeg, Foot or Toes of either side.
bool is_leg_joint(const std::string& name);

// frames x dimension floats, row-major.
struct PoseFeatures {
  int frames = 0;
  int dimension = 0;
  std::vector<float> values;

  const float* frame(int f) const { return values.data() + static_cast<size_t>(f) * dimension; }
};

// For each joint in `joints` (skeleton indices): its world position relative to the root, its
// world rotation and its velocity (cm per frame), all expressed in the frame's local frame.
// Frame 0's velocity repeats frame 1's.
PoseFeatures compute_pose_features(const GlobalPoses& poses, const RootTrajectory& root,
                                   const std::vector<int>& joints);

// The foot joints' heights and speeds read back from (denormalised) features over
// feature_joint_names(): for contacts and foot skating of generated motion.
FootJoints foot_joints_from_features(const float* features, int frames);

// Mean and standard deviation per feature dimension over a training set.
class NormalizationStats {
 public:
  NormalizationStats() = default;
  NormalizationStats(std::vector<float> mean, std::vector<float> std)
      : mean_(std::move(mean)), std_(std::move(std)) {}

  // Accumulates frames x dimension values (double sums, so order does not matter much).
  void accumulate(const float* values, int frames, int dimension);
  // Turns the sums into mean and std; tiny deviations are floored so that normalising a
  // constant dimension does not blow up.
  void finalize(float min_std = 1e-3f);

  int dimension() const { return static_cast<int>(mean_.size()); }
  const std::vector<float>& mean() const { return mean_; }
  const std::vector<float>& std() const { return std_; }

  void normalize(float* values, int frames) const;
  void denormalize(float* values, int frames) const;

 private:
  std::vector<float> mean_, std_;
  std::vector<double> sum_, sum_squares_;
  long count_ = 0;
};

}  // namespace motionstyle
