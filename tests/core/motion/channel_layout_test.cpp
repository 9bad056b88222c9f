#include "core/motion/channel_layout.h"

#include <gtest/gtest.h>

#include "core/motion/bvh.h"
#include "core/motion/kinematics.h"
#include "test_support.h"

namespace motionstyle {
namespace {

TEST(ChannelLayout, RotationsOnlyBelowTheRootKeepEveryJointWhereItWas) {
  for (const char* name : {"dataset-2_walk_normal_001", "dataset-2_run_active_003"}) {
    const Clip clip = testing::load_sample(name);
    const Clip rotations = with_rotation_channels(clip);
    const Skeleton& sk = *rotations.skeleton;
    ASSERT_EQ(sk.joint_count(), clip.skeleton->joint_count());
    EXPECT_EQ(sk.joint(0).channels.size(), 6u);
    EXPECT_EQ(length(sk.joint(0).offset), 0.0);
    for (int j = 1; j < sk.joint_count(); ++j) {
      EXPECT_FALSE(sk.joint(j).has_position_channels) << sk.joint(j).name;
    }
    const GlobalPoses a = forward_kinematics(clip), b = forward_kinematics(rotations);
    double worst = 0, worst_angle = 0;
    for (int f = 0; f < a.frames; ++f) {
      for (int j = 0; j < a.joints; ++j) {
        // The static joint_Root is the one joint that moves: it carries the hips' motion now.
        if (j > 0) worst = std::max(worst, length(a.position(f, j) - b.position(f, j)));
        worst_angle = std::max(worst_angle, angle_between(a.rotation(f, j), b.rotation(f, j)));
      }
    }
    EXPECT_LT(worst, 1e-3) << name;  // cm: the capture's position channels differ from OFFSET by 1e-5.
    EXPECT_LT(worst_angle, 1e-6) << name;
  }
}

TEST(ChannelLayout, RoundTripsThroughBvhText) {
  const Clip rotations = with_rotation_channels(testing::load_sample("dataset-2_walk_normal_001"));
  const std::string text = format_bvh(rotations);
  EXPECT_NE(text.find("CHANNELS 3 Zrotation Xrotation Yrotation"), std::string::npos);
  auto again = parse_bvh(text);
  ASSERT_TRUE(again.ok()) << again.message();
  EXPECT_EQ(again.value().skeleton->channel_count(), 6 + 3 * 21);
}

TEST(ChannelLayout, Names) {
  EXPECT_EQ(channel_layout_from_name("rotations"), ChannelLayout::kRotations);
  EXPECT_EQ(channel_layout_from_name("input"), ChannelLayout::kInput);
  EXPECT_FALSE(channel_layout_from_name("positions"));
}

}  // namespace
}  // namespace motionstyle
