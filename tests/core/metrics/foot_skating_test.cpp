#include "core/metrics/foot_skating.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/motion/features.h"
#include "core/motion/analysis.h"
#include "test_support.h"

namespace motionstyle {
namespace {

TEST(FootSkating, WeightsSpeedByNearnessToTheGround) {
  // On the ground: full weight. At H: 2 - 2 = 0. Halfway: 2 - sqrt(2).
  const FootTrack track{{0.0, 2.5, 1.25, 10.0}, {2.0, 5.0, 1.0, 9.0}};
  EXPECT_NEAR(foot_skating({track}), (2.0 + 0.0 + (2 - std::sqrt(2.0)) * 1.0 + 0.0) / 4, 1e-12);
  EXPECT_EQ(foot_skating({}), 0.0);
}

TEST(FootSkating, RealWalkSkatesLittleAndASlidingCopySkatesMore) {
  const ClipAnalysis a = analyse_clip(testing::load_sample("dataset-2_walk_normal_001")).value();
  const FootJoints feet = foot_joints_from_features(a.features.values.data(), a.features.frames);
  std::vector<FootTrack> tracks, sliding;
  for (int k = 0; k < 4; ++k) {
    const double floor = *std::min_element(feet.height[k].begin(), feet.height[k].end());
    FootTrack t;
    for (double h : feet.height[k]) t.height.push_back(h - floor);
    t.speed = feet.speed[k];
    tracks.push_back(t);
    for (double& v : t.speed) v += 2.0;  // Every foot slides 2 cm per frame more.
    sliding.push_back(t);
  }
  const double real = foot_skating(tracks);
  EXPECT_GT(real, 0.0);
  EXPECT_LT(real, 1.0);
  EXPECT_GT(foot_skating(sliding), real + 0.5);
}

TEST(FootSkating, PlantedFootDriftIsTheFarthestTheLessMovingJointGoes) {
  // One skeleton-free pose set: joints 0 and 1 the left ankle and toe, 2 and 3 the right.
  GlobalPoses poses;
  poses.frames = 8;
  poses.joints = 4;
  for (int f = 0; f < poses.frames; ++f) {
    poses.positions.push_back({0.5 * f, 0, 0});  // Left ankle slides 0.5 cm a frame...
    poses.positions.push_back({0, 0, 10});       // ...its toe stays.
    poses.positions.push_back({30, 0, 0.3 * f}); // Right: both slide, the toe more.
    poses.positions.push_back({30, 0, 10 + 0.6 * f});
  }
  poses.rotations.assign(poses.positions.size(), Quat());
  BodyJoints body;
  body.ankle_left = 0;
  body.toe_left = 1;
  body.ankle_right = 2;
  body.toe_right = 3;
  ContactLabels planted(8, {1, 0});
  EXPECT_NEAR(planted_foot_drift(poses, body, planted), 0.0, 1e-12);  // The left toe holds.
  planted.assign(8, {0, 1});
  EXPECT_NEAR(planted_foot_drift(poses, body, planted), 0.3 * 7, 1e-12);
  planted.assign(8, {0, 0});
  for (int f = 0; f < kMinimumStanceFrames - 1; ++f) planted[f] = {0, 1};  // Too short a stance.
  EXPECT_EQ(planted_foot_drift(poses, body, planted), -1.0);
}

}  // namespace
}  // namespace motionstyle
