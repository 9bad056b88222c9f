#include "core/motion/rig_proportions.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/motion/analysis.h"
#include "core/motion/features.h"
#include "test_support.h"

namespace motionstyle {
namespace {

constexpr const char* kWalk = "dataset-2_walk_normal_001";

int slot(const char* name) {
  const auto& names = feature_joint_names();
  return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
}

TEST(RigProportions, EachModelJointHangsFromItsModelParentAtItsRestDistance) {
  const Clip clip = testing::load_sample(kWalk);
  auto proportions = rig_proportions(*clip.skeleton);
  ASSERT_TRUE(proportions.ok()) << proportions.message();
  const RigProportions& p = proportions.value();
  ASSERT_EQ(p.parent_slot.size(), feature_joint_names().size());
  EXPECT_EQ(p.parent_slot[slot("Hips")], -1);
  EXPECT_EQ(p.parent_slot[slot("LowerArm_L")], slot("UpperArm_L"));
  EXPECT_EQ(p.parent_slot[slot("Toes_R")], slot("Foot_R"));
  const Skeleton& skeleton = *clip.skeleton;
  EXPECT_NEAR(p.length[slot("LowerArm_L")], length(skeleton.joint(skeleton.find("LowerArm_L")).offset), 1e-9);
  EXPECT_NEAR(p.hip_height, hip_height(skeleton).value(), 1e-9);
}

TEST(RigProportions, AMissingJointIsNamed) {
  RawSkeleton raw = testing::load_sample(kWalk).skeleton->ToRaw();
  for (RawJoint& joint : raw.joints) {
    if (joint.name == "Hand_L") joint.name = "Paw_L";
  }
  auto proportions = rig_proportions(Skeleton::Build(raw).value());
  ASSERT_FALSE(proportions.ok());
  EXPECT_NE(proportions.message().find("Hand_L"), std::string::npos);
}

TEST(RigProportions, TheCapturesOwnRigIsLeftExactlyAsItIs) {
  const Clip clip = testing::load_sample(kWalk);
  const RigProportions own = rig_proportions(*clip.skeleton).value();
  auto plain = analyse_clip(clip), relaid = analyse_clip(clip, {}, {}, 1.0, &own);
  ASSERT_TRUE(plain.ok() && relaid.ok());
  EXPECT_EQ(plain.value().features.values, relaid.value().features.values);
  EXPECT_EQ(plain.value().contacts, relaid.value().contacts);
}

}  // namespace
}  // namespace motionstyle
