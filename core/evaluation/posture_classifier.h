// A judge of style that sees posture only: per-joint mean and spread, over 2 s windows, of the
// joint positions relative to the hips' ground point in the body's facing frame. No velocities
// and no root motion, so the hip velocity that the method keeps from the content cannot decide
// its verdict (the bundled StyleClassifier reads every feature, velocities included).
#pragma once

#include <vector>

#include "core/motion/features.h"

namespace motionstyle {

constexpr int kPostureWindowFrames = 60;  // 2 s at 30 fps.
constexpr int kPostureWindowStride = 30;

// One statistics vector per window of `features` (over feature_joint_names(), denormalised, as
// analyse_clip gives them): per joint, the mean of x, y, z, then their standard deviations.
// Empty when the clip is shorter than a window.
std::vector<std::vector<float>> posture_statistics(const PoseFeatures& features);

// posture_statistics followed, per joint, by the mean and standard deviation of each axis of its
// velocity (cm per frame in the body's facing frame; the root's is the body's travel): what a
// judge that counts speeds as well as posture reads, as a full-feature judge does.
std::vector<std::vector<float>> motion_statistics(const PoseFeatures& features);

// Which statistics a judge reads.
enum class JudgedStatistics { kPosture, kPostureAndSpeeds };

// How far the joints range about their mean pose: the standard deviations of
// posture_statistics averaged over joints, axes and windows (cm); 0 for a clip shorter than a
// window.
double posture_spread_cm(const PoseFeatures& features);

class PostureClassifier {
 public:
  // Multinomial logistic regression on standardised statistics, trained by full-batch
  // gradient descent with a small L2 penalty; deterministic. labels[i] in [0, classes).
  // `samples` are the `statistics` of training windows.
  static PostureClassifier Train(const std::vector<std::vector<float>>& samples, const std::vector<int>& labels,
                                 int classes, JudgedStatistics statistics = JudgedStatistics::kPosture);

  // The statistics this judge reads, one vector per window of `features`.
  std::vector<std::vector<float>> statistics(const PoseFeatures& features) const;

  // The class with the highest mean probability over the clip's windows; -1 if the clip is
  // shorter than a window.
  int classify(const PoseFeatures& features) const;

  // The clip's statistics averaged over its windows, standardised as the classifier reads them
  // (each in units of its spread over the training windows); empty if shorter than a window.
  std::vector<double> standardised(const PoseFeatures& features) const;

 private:
  std::vector<double> probabilities(const std::vector<float>& sample) const;

  JudgedStatistics statistics_ = JudgedStatistics::kPosture;
  int classes_ = 0, dimension_ = 0;
  std::vector<double> mean_, scale_;  // Standardisation of the inputs.
  std::vector<double> weights_;       // classes x (dimension + 1), the bias last.
};

}  // namespace motionstyle
