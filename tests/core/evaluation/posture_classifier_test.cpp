#include "core/evaluation/posture_classifier.h"

#include <gtest/gtest.h>

#include <random>

namespace motionstyle {
namespace {

constexpr int kJoints = 3;

// A clip's features with every joint's local position at `height` (+ noise); velocities and
// rotations are noise, which the judge must not read.
PoseFeatures standing_at(double height, int frames, std::mt19937* rng) {
  std::normal_distribution<float> noise(0.f, 1.f);
  PoseFeatures f;
  f.frames = frames;
  f.dimension = kJoints * kFeaturesPerJoint;
  f.values.resize(static_cast<size_t>(frames) * f.dimension);
  for (int t = 0; t < frames; ++t) {
    for (int j = 0; j < kJoints; ++j) {
      float* v = f.values.data() + static_cast<size_t>(t) * f.dimension + j * kFeaturesPerJoint;
      for (int k = 0; k < kFeaturesPerJoint; ++k) v[k] = 20.f * noise(*rng);
      v[0] = 0.5f * noise(*rng);
      v[1] = static_cast<float>(height + 10 * j) + 0.5f * noise(*rng);
      v[2] = 0.5f * noise(*rng);
    }
  }
  return f;
}

TEST(PostureClassifier, StatisticsAreMeanAndSpreadPerWindow) {
  std::mt19937 rng(1);
  const PoseFeatures f = standing_at(90, 150, &rng);
  const auto windows = posture_statistics(f);
  ASSERT_EQ(windows.size(), 4u);  // Starts 0, 30, 60, 90.
  ASSERT_EQ(windows[0].size(), static_cast<size_t>(kJoints * 6));
  EXPECT_NEAR(windows[0][1], 90.0, 0.3);   // Joint 0's mean height.
  EXPECT_NEAR(windows[0][6 + 1], 100.0, 0.3);
  EXPECT_NEAR(windows[0][3 + 1], 0.5, 0.15);  // Its spread.
  EXPECT_TRUE(posture_statistics(standing_at(90, 59, &rng)).empty());
}

TEST(PostureClassifier, PlayedBackwardsIsTheSamePosture) {
  std::mt19937 rng(2);
  PoseFeatures f = standing_at(90, kPostureWindowFrames, &rng), reversed = f;
  for (int t = 0; t < f.frames; ++t) {
    std::copy_n(f.frame(f.frames - 1 - t), f.dimension, reversed.values.data() + static_cast<size_t>(t) * f.dimension);
  }
  const auto a = posture_statistics(f)[0], b = posture_statistics(reversed)[0];
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-3);
}

TEST(PostureClassifier, TellsPosturesApartOnClipsItDidNotSee) {
  std::mt19937 rng(3);
  std::vector<std::vector<float>> samples;
  std::vector<int> labels;
  const double heights[3] = {85, 88, 91};  // Three "styles" a few cm apart.
  for (int clip = 0; clip < 20; ++clip) {
    for (int style = 0; style < 3; ++style) {
      for (auto& w : posture_statistics(standing_at(heights[style], 120, &rng))) {
        samples.push_back(w);
        labels.push_back(style);
      }
    }
  }
  const PostureClassifier judge = PostureClassifier::Train(samples, labels, 3);
  int right = 0;
  for (int clip = 0; clip < 10; ++clip) {
    for (int style = 0; style < 3; ++style) right += judge.classify(standing_at(heights[style], 90, &rng)) == style;
  }
  EXPECT_EQ(right, 30);
  EXPECT_EQ(judge.classify(standing_at(85, 30, &rng)), -1);  // Shorter than a window.
}

// Two "styles" of one posture whose joints move at different speeds: the posture judge cannot
// tell them apart, the judge of posture and speeds can (motion_statistics).
TEST(PostureClassifier, AJudgeOfSpeedsTellsApartWhatThePostureJudgeCannot) {
  std::mt19937 rng(4);
  std::normal_distribution<float> noise(0.f, 1.f);
  const auto moving_at = [&](float speed, int frames) {
    PoseFeatures f = standing_at(88, frames, &rng);
    for (int t = 0; t < frames; ++t) {
      for (int j = 0; j < kJoints; ++j) {
        float* v = f.values.data() + static_cast<size_t>(t) * f.dimension + j * kFeaturesPerJoint;
        for (int axis = 9; axis < 12; ++axis) v[axis] = speed * (t % 2 ? 1.f : -1.f) + 0.5f * noise(rng);
      }
    }
    return f;
  };
  ASSERT_EQ(motion_statistics(moving_at(1, 60))[0].size(), static_cast<size_t>(kJoints * 12));
  std::vector<std::vector<float>> posture_samples, full_samples;
  std::vector<int> labels;
  const float speeds[2] = {1, 4};  // Limbs swinging 1 and 4 cm a frame.
  for (int clip = 0; clip < 20; ++clip) {
    for (int style = 0; style < 2; ++style) {
      const PoseFeatures f = moving_at(speeds[style], 90);
      for (auto& w : posture_statistics(f)) {
        posture_samples.push_back(w);
        labels.push_back(style);
      }
      for (auto& w : motion_statistics(f)) full_samples.push_back(w);
    }
  }
  const PostureClassifier posture = PostureClassifier::Train(posture_samples, labels, 2);
  const PostureClassifier full = PostureClassifier::Train(full_samples, labels, 2, JudgedStatistics::kPostureAndSpeeds);
  int posture_right = 0, full_right = 0;
  for (int clip = 0; clip < 10; ++clip) {
    for (int style = 0; style < 2; ++style) {
      const PoseFeatures f = moving_at(speeds[style], 90);
      posture_right += posture.classify(f) == style;
      full_right += full.classify(f) == style;
    }
  }
  EXPECT_EQ(full_right, 20);
  EXPECT_LE(posture_right, 15);  // About chance (10 of 20).
}

}  // namespace
}  // namespace motionstyle
