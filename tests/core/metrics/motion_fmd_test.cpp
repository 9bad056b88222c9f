#include "core/metrics/motion_fmd.h"

#include <gtest/gtest.h>

#include "core/metrics/foot_skating.h"
#include "core/motion/analysis.h"
#include "test_support.h"

namespace motionstyle {
namespace {

TEST(MotionFmd, TakesTheVelocityOfEveryJointOfEveryFrame) {
  const int joints = static_cast<int>(feature_joint_names().size());
  std::vector<float> features(static_cast<size_t>(2) * joints * kFeaturesPerJoint, 0.f);
  features[9] = 1.f;                                      // Frame 0, joint 0, velocity x.
  features[joints * kFeaturesPerJoint + 11] = 2.f;        // Frame 1, joint 0, velocity z.
  features[joints * kFeaturesPerJoint + 1] = 100.f;       // A position: not a velocity.
  GaussianFit fit(joint_velocity_dimension());
  add_joint_velocities(features.data(), 2, &fit);
  ASSERT_EQ(fit.count(), 2);
  const std::vector<double> mean = fit.mean();
  EXPECT_DOUBLE_EQ(mean[0], 0.5);
  EXPECT_DOUBLE_EQ(mean[2], 1.0);
  for (size_t i = 3; i < mean.size(); ++i) EXPECT_EQ(mean[i], 0.0);
}

TEST(MotionFmd, TwoHalvesOfAWalkAreCloserThanAWalkAndAWave) {
  // Frames [begin, end) of a sample clip, fitted.
  const auto fit_of = [](const char* name, double begin, double end) {
    const ClipAnalysis a = analyse_clip(testing::load_sample(name)).value();
    const int first = static_cast<int>(begin * a.features.frames), last = static_cast<int>(end * a.features.frames);
    GaussianFit fit(joint_velocity_dimension());
    add_joint_velocities(a.features.values.data() + static_cast<size_t>(first) * a.features.dimension, last - first, &fit);
    return fit;
  };
  const GaussianFit first = fit_of("dataset-2_walk_elderly_002", 0.0, 0.5),
                    second = fit_of("dataset-2_walk_elderly_002", 0.5, 1.0),
                    wave = fit_of("dataset-2_wave-both-hands_feminine_005", 0.0, 1.0);
  const double halves = frechet_distance(first.mean(), first.covariance(), second.mean(), second.covariance());
  const double walk_wave = frechet_distance(first.mean(), first.covariance(), wave.mean(), wave.covariance());
  EXPECT_LT(halves, 0.5 * walk_wave);
  EXPECT_NEAR(frechet_distance(first.mean(), first.covariance(), first.mean(), first.covariance()), 0.0, 1e-4);
}

TEST(FootTracksAboveFloor, MeasuresFromTheLowPercentileOfBothFeet) {
  FootJoints feet;
  for (int k = 0; k < 4; ++k) {
    for (int f = 0; f < 100; ++f) {
      feet.height[k].push_back(10.0 + k + f);  // Ankles from 10/12, toes from 11/13.
      feet.speed[k].push_back(1.0);
    }
  }
  const std::vector<FootTrack> tracks = foot_tracks_above_floor(feet);
  ASSERT_EQ(tracks.size(), 4u);
  // Ankles (left, then right): both feet's 200 heights 10, 11, 12, 12, 13, 13, ...; the 5th
  // percentile (index 10 of them sorted) is 16.
  EXPECT_DOUBLE_EQ(tracks[0].height[0], 10.0 - 16.0);
  EXPECT_DOUBLE_EQ(tracks[1].height[0], 12.0 - 16.0);
  EXPECT_EQ(tracks[0].speed, feet.speed[0]);
}

}  // namespace
}  // namespace motionstyle
