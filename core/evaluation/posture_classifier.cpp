#include "core/evaluation/posture_classifier.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace motionstyle {
namespace {

constexpr int kIterations = 400;
constexpr double kL2 = 1e-4;

void softmax(std::vector<double>* logits) {
  const double top = *std::max_element(logits->begin(), logits->end());
  double sum = 0;
  for (double& v : *logits) sum += (v = std::exp(v - top));
  for (double& v : *logits) v /= sum;
}

// The mean and standard deviation of feature `channel` over the window of frames from `start`.
std::pair<float, float> window_mean_and_spread(const PoseFeatures& features, int start, int channel) {
  double sum = 0, squares = 0;
  for (int f = start; f < start + kPostureWindowFrames; ++f) {
    const double v = features.frame(f)[channel];
    sum += v;
    squares += v * v;
  }
  const double mean = sum / kPostureWindowFrames;
  return {static_cast<float>(mean),
          static_cast<float>(std::sqrt(std::max(0.0, squares / kPostureWindowFrames - mean * mean)))};
}

}  // namespace

std::vector<std::vector<float>> posture_statistics(const PoseFeatures& features) {
  const int joints = features.dimension / kFeaturesPerJoint;
  std::vector<std::vector<float>> out;
  for (int start = 0; start + kPostureWindowFrames <= features.frames; start += kPostureWindowStride) {
    std::vector<float> statistics(static_cast<size_t>(joints) * 6);
    for (int j = 0; j < joints; ++j) {
      for (int axis = 0; axis < 3; ++axis) {
        const auto [mean, spread] = window_mean_and_spread(features, start, j * kFeaturesPerJoint + axis);
        statistics[j * 6 + axis] = mean;
        statistics[j * 6 + 3 + axis] = spread;
      }
    }
    out.push_back(std::move(statistics));
  }
  return out;
}

std::vector<std::vector<float>> motion_statistics(const PoseFeatures& features) {
  std::vector<std::vector<float>> out = posture_statistics(features);
  const int joints = features.dimension / kFeaturesPerJoint;
  constexpr int kVelocity = 9;  // A joint's velocity after its position (3) and rotation (6).
  for (size_t w = 0; w < out.size(); ++w) {
    const int start = static_cast<int>(w) * kPostureWindowStride;
    for (int j = 0; j < joints; ++j) {
      for (int axis = 0; axis < 3; ++axis) {
        const auto [mean, spread] = window_mean_and_spread(features, start, j * kFeaturesPerJoint + kVelocity + axis);
        out[w].push_back(mean);
        out[w].push_back(spread);
      }
    }
  }
  return out;
}

double posture_spread_cm(const PoseFeatures& features) {
  double sum = 0;
  long count = 0;
  for (const auto& statistics : posture_statistics(features)) {
    for (size_t i = 0; i < statistics.size(); ++i) {
      if (i % 6 < 3) continue;  // The means.
      sum += statistics[i];
      ++count;
    }
  }
  return count ? sum / count : 0.0;
}

PostureClassifier PostureClassifier::Train(const std::vector<std::vector<float>>& samples,
                                           const std::vector<int>& labels, int classes,
                                           JudgedStatistics statistics) {
  PostureClassifier c;
  c.classes_ = classes;
  c.statistics_ = statistics;
  if (samples.empty()) return c;
  const int d = static_cast<int>(samples[0].size());
  const double n = static_cast<double>(samples.size());
  c.dimension_ = d;
  c.mean_.assign(d, 0.0);
  c.scale_.assign(d, 0.0);
  for (const auto& s : samples)
    for (int i = 0; i < d; ++i) c.mean_[i] += s[i] / n;
  for (const auto& s : samples)
    for (int i = 0; i < d; ++i) c.scale_[i] += (s[i] - c.mean_[i]) * (s[i] - c.mean_[i]) / n;
  for (double& v : c.scale_) v = 1.0 / std::max(1e-6, std::sqrt(v));

  std::vector<std::vector<double>> x(samples.size(), std::vector<double>(d + 1, 1.0));
  for (size_t k = 0; k < samples.size(); ++k)
    for (int i = 0; i < d; ++i) x[k][i] = (samples[k][i] - c.mean_[i]) * c.scale_[i];
  const int width = d + 1;
  // The step: 1 / L, where L = 0.5 lambda_max(X'X / n) + L2 bounds the curvature of the mean
  // cross-entropy; lambda_max by power iteration.
  std::vector<double> v(width, 1.0), xv(x.size());
  double lambda = 0;
  for (int iteration = 0; iteration < 30; ++iteration) {
    for (size_t k = 0; k < x.size(); ++k) {
      xv[k] = 0;
      for (int i = 0; i < width; ++i) xv[k] += x[k][i] * v[i];
    }
    std::vector<double> next(width, 0.0);
    for (size_t k = 0; k < x.size(); ++k)
      for (int i = 0; i < width; ++i) next[i] += x[k][i] * xv[k] / n;
    double norm = 0;
    for (double e : next) norm += e * e;
    norm = std::sqrt(norm);
    lambda = norm / std::sqrt(std::inner_product(v.begin(), v.end(), v.begin(), 0.0));
    for (int i = 0; i < width; ++i) v[i] = next[i] / norm;
  }
  const double step = 1.0 / (0.5 * lambda + kL2);

  // Nesterov's accelerated gradient from zero (the loss is convex; this step keeps it stable).
  c.weights_.assign(static_cast<size_t>(classes) * width, 0.0);
  std::vector<double> previous = c.weights_, ahead(c.weights_.size()), gradient(c.weights_.size()), p(classes);
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    const double momentum = iteration / (iteration + 3.0);
    for (size_t i = 0; i < ahead.size(); ++i) ahead[i] = c.weights_[i] + momentum * (c.weights_[i] - previous[i]);
    for (size_t i = 0; i < gradient.size(); ++i) gradient[i] = kL2 * ahead[i];
    for (size_t k = 0; k < x.size(); ++k) {
      for (int m = 0; m < classes; ++m) {
        double logit = 0;
        for (int i = 0; i < width; ++i) logit += ahead[m * width + i] * x[k][i];
        p[m] = logit;
      }
      softmax(&p);
      for (int m = 0; m < classes; ++m) {
        const double error = (p[m] - (labels[k] == m ? 1.0 : 0.0)) / n;
        for (int i = 0; i < width; ++i) gradient[m * width + i] += error * x[k][i];
      }
    }
    previous = c.weights_;
    for (size_t i = 0; i < c.weights_.size(); ++i) c.weights_[i] = ahead[i] - step * gradient[i];
  }
  return c;
}

std::vector<double> PostureClassifier::probabilities(const std::vector<float>& sample) const {
  const int width = dimension_ + 1;
  std::vector<double> p(classes_);
  for (int m = 0; m < classes_; ++m) {
    double logit = weights_[m * width + dimension_];
    for (int i = 0; i < dimension_; ++i) logit += weights_[m * width + i] * (sample[i] - mean_[i]) * scale_[i];
    p[m] = logit;
  }
  softmax(&p);
  return p;
}

std::vector<std::vector<float>> PostureClassifier::statistics(const PoseFeatures& features) const {
  return statistics_ == JudgedStatistics::kPosture ? posture_statistics(features) : motion_statistics(features);
}

std::vector<double> PostureClassifier::standardised(const PoseFeatures& features) const {
  const auto windows = statistics(features);
  if (windows.empty() || dimension_ == 0) return {};
  std::vector<double> mean(dimension_, 0.0);
  for (const auto& w : windows) {
    for (int i = 0; i < dimension_; ++i) mean[i] += (w[i] - mean_[i]) * scale_[i] / windows.size();
  }
  return mean;
}

int PostureClassifier::classify(const PoseFeatures& features) const {
  const auto windows = statistics(features);
  if (windows.empty() || classes_ == 0) return -1;
  std::vector<double> mean(classes_, 0.0);
  for (const auto& w : windows) {
    const std::vector<double> p = probabilities(w);
    for (int m = 0; m < classes_; ++m) mean[m] += p[m];
  }
  return static_cast<int>(std::max_element(mean.begin(), mean.end()) - mean.begin());
}

}  // namespace motionstyle
