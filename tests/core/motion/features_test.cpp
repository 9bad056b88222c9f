#include "core/motion/features.h"

#include <gtest/gtest.h>

#include "core/motion/rotation.h"
#include "test_support.h"

namespace motionstyle {
namespace {

PoseFeatures features_of(const Clip& clip) {
  const GlobalPoses poses = forward_kinematics(clip);
  const BodyJoints body = BodyJoints::Resolve(*clip.skeleton).value();
  const RootTrajectory root = compute_root_trajectory(poses, body, clip.frame_time);
  const auto joints = resolve_joints(*clip.skeleton, feature_joint_names()).value();
  return compute_pose_features(poses, root, joints);
}

TEST(PoseFeatures, HaveTwelveValuesPerJointInTheLocalFrame) {
  const Clip clip = testing::load_sample("dataset-2_walk_normal_001");
  const PoseFeatures features = features_of(clip);
  EXPECT_EQ(features.frames, clip.frames);
  EXPECT_EQ(features.dimension, 21 * kFeaturesPerJoint);
  const int hips = 0;  // First feature joint.
  for (int f = 0; f < features.frames; ++f) {
    const float* hip = features.frame(f) + hips * kFeaturesPerJoint;
    EXPECT_NEAR(hip[0], 0.f, 1e-3);  // The root is under the hips.
    EXPECT_NEAR(hip[2], 0.f, 1e-3);
    EXPECT_GT(hip[1], 80.f);          // Hip height, cm.
    std::array<double, 6> six_d;
    for (int i = 0; i < 6; ++i) six_d[i] = hip[3 + i];
    EXPECT_NEAR(length(Vec3{six_d[0], six_d[1], six_d[2]}), 1.0, 1e-5);
    EXPECT_GT(hip[11], -1.f);  // Walking forward: local z velocity is not backwards.
  }
}

TEST(PoseFeatures, AreInvariantToWhereTheClipIsOnTheGround) {
  Clip clip = testing::load_sample("dataset-2_run_active_003");
  const PoseFeatures before = features_of(clip);
  const int hips = clip.skeleton->find("Hips");
  for (int f = 0; f < clip.frames; ++f) {
    clip.frame(f)[clip.skeleton->joint(hips).first_channel + 0] += 250.0;  // Xposition
    clip.frame(f)[clip.skeleton->joint(hips).first_channel + 2] -= 80.0;   // Zposition
  }
  const PoseFeatures after = features_of(clip);
  for (size_t i = 0; i < before.values.size(); ++i) {
    ASSERT_NEAR(before.values[i], after.values[i], 1e-3);
  }
}

TEST(NormalizationStats, NormaliseThenDenormaliseIsIdentity) {
  const PoseFeatures a = features_of(testing::load_sample("dataset-2_walk_normal_001"));
  const PoseFeatures b = features_of(testing::load_sample("dataset-2_run_active_003"));
  NormalizationStats stats;
  stats.accumulate(a.values.data(), a.frames, a.dimension);
  stats.accumulate(b.values.data(), b.frames, b.dimension);
  stats.finalize();
  ASSERT_EQ(stats.dimension(), a.dimension);
  std::vector<float> values = a.values;
  stats.normalize(values.data(), a.frames);
  // Normalised hip height over the walk is near zero mean, unit-ish scale.
  double sum = 0;
  for (int f = 0; f < a.frames; ++f) sum += values[static_cast<size_t>(f) * a.dimension + 1];
  EXPECT_LT(std::fabs(sum / a.frames), 2.0);
  stats.denormalize(values.data(), a.frames);
  for (size_t i = 0; i < values.size(); ++i) ASSERT_NEAR(values[i], a.values[i], 1e-3);
  for (float s : stats.std()) EXPECT_GE(s, 1e-3f);
}

}  // namespace
}  // namespace motionstyle
