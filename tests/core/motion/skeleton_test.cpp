#include "core/motion/skeleton.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace motionstyle {
namespace {

RawJoint joint(std::string name, int parent, Vec3 offset = {}) {
  RawJoint j;
  j.name = std::move(name);
  j.parent = parent;
  j.offset = offset;
  return j;
}

TEST(Skeleton, BuildOrdersParentsBeforeChildren) {
  RawSkeleton raw;
  raw.joints = {joint("Hand", 2), joint("Root", -1), joint("Arm", 1)};
  auto skeleton = Skeleton::Build(raw);
  ASSERT_TRUE(skeleton.ok()) << skeleton.message();
  const Skeleton& sk = skeleton.value();
  EXPECT_EQ(sk.joint(0).name, "Root");
  EXPECT_EQ(sk.joint(1).name, "Arm");
  EXPECT_EQ(sk.joint(2).name, "Hand");
  EXPECT_EQ(sk.joint(2).parent, 1);
  EXPECT_EQ(sk.find("Hand"), 2);
  EXPECT_EQ(sk.find("Tail"), -1);
  EXPECT_EQ(sk.children(0), std::vector<int>{1});
}

TEST(RawSkeleton, ValidateRejectsCyclesDuplicatesAndBadChannels) {
  RawSkeleton cycle;
  cycle.joints = {joint("A", 1), joint("B", 0)};
  EXPECT_NE(cycle.Validate().message().find("cycle"), std::string::npos);

  RawSkeleton duplicate;
  duplicate.joints = {joint("A", -1), joint("A", 0)};
  EXPECT_NE(duplicate.Validate().message().find("used twice"), std::string::npos);

  RawSkeleton channels;
  channels.joints = {joint("A", -1)};
  channels.joints[0].channels = {Channel::kXposition, Channel::kXposition, Channel::kYposition};
  EXPECT_NE(channels.Validate().message().find("twice"), std::string::npos);

  RawSkeleton empty;
  EXPECT_FALSE(empty.Validate().ok());
}

TEST(Skeleton, ResolveJointsListsEveryMissingJoint) {
  const Clip clip = testing::load_sample("dataset-2_walk_normal_001");
  EXPECT_TRUE(resolve_joints(*clip.skeleton, model_joint_names()).ok());
  auto missing = resolve_joints(*clip.skeleton, {"Hips", "Tail", "Wing_L"});
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.message(), "missing joints: Tail, Wing_L");
}

TEST(Skeleton, NameMapResolvesAnotherRigsNames) {
  RawSkeleton raw;
  raw.joints = {joint("mixamorig:Hips", -1), joint("mixamorig:LeftUpLeg", 0)};
  auto sk = Skeleton::Build(raw);
  ASSERT_TRUE(sk.ok());
  const JointNameMap names({{"Hips", "mixamorig:Hips"}, {"UpperLeg_L", "mixamorig:LeftUpLeg"}});
  auto found = resolve_joints(sk.value(), {"Hips", "UpperLeg_L"}, names);
  ASSERT_TRUE(found.ok()) << found.message();
  EXPECT_EQ(found.value(), (std::vector<int>{0, 1}));
  auto missing = resolve_joints(sk.value(), {"Hips", "Foot_L"}, names);
  EXPECT_EQ(missing.message(), "missing joints: Foot_L");
}

TEST(Skeleton, HipHeightIsTheStraightLegLength) {
  const Clip clip = testing::load_sample("dataset-2_walk_normal_001");
  auto height = hip_height(*clip.skeleton);
  ASSERT_TRUE(height.ok());
  // Thigh 39.08 cm + shin 40.99 cm on this rig.
  EXPECT_NEAR(height.value(), 39.08 + 40.99, 0.05);
}

}  // namespace
}  // namespace motionstyle
