#include "core/motion/feature_mirror.h"

#include <gtest/gtest.h>

#include "core/motion/analysis.h"
#include "test_support.h"

namespace motionstyle {
namespace {

TEST(FeatureMirror, EqualsFeaturesOfTheMirroredClip) {
  const Clip clip = testing::load_sample("dataset-2_walk-turn-left_exhausted_004");
  const ClipAnalysis original = analyse_clip(clip).value();
  const ClipAnalysis mirrored = analyse_clip(mirror(clip)).value();
  const auto joints = resolve_joints(*clip.skeleton, feature_joint_names()).value();
  const FeatureMirror m =
      FeatureMirror::FromPlan(plan_mirror(*clip.skeleton, decode_poses(clip)), joints);

  std::vector<float> out(original.features.values.size());
  m.mirror_features(original.features.values.data(), original.features.frames, out.data());
  for (size_t i = 0; i < out.size(); ++i) {
    ASSERT_NEAR(out[i], mirrored.features.values[i], 2e-3) << "value " << i;
  }
  const HipVelocity h = mirror_hip_velocity(original.hip);
  for (int f = 0; f < h.frames(); ++f) {
    ASSERT_LT(length(h.velocity[f] - mirrored.hip.velocity[f]), 1e-4);
    ASSERT_NEAR(h.yaw_rate[f], mirrored.hip.yaw_rate[f], 1e-6);
  }
}

TEST(FeatureMirror, ContactsSwapFeet) {
  const ContactLabels c = {{1, 0}, {1, 1}, {0, 1}};
  const ContactLabels m = mirror_contacts(c);
  EXPECT_EQ(m[0], (std::array<uint8_t, 2>{0, 1}));
  EXPECT_EQ(m[2], (std::array<uint8_t, 2>{1, 0}));
}

}  // namespace
}  // namespace motionstyle
