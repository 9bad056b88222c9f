#include "core/motion/rig_presets.h"

#include <gtest/gtest.h>

#include "core/motion/features.h"
#include "core/motion/kinematics.h"
#include "rig_fixtures.h"
#include "test_support.h"

namespace motionstyle {
namespace {

const std::vector<std::string> kOtherRigs = {"mixamo", "cmu", "unreal", "rigify", "blender"};

TEST(RigPresets, RecognisesEachNamingSchemeWithoutAJointMap) {
  const Clip clip = testing::load_sample("dataset-2_walk_normal_001");
  EXPECT_EQ(match_rig(*clip.skeleton).value().rig, "bandai-namco");
  for (const std::string& rig : kOtherRigs) {
    const Clip renamed = testing::clip_as_rig(clip, rig);
    auto match = match_rig(*renamed.skeleton);
    ASSERT_TRUE(match.ok()) << rig << ": " << match.message();
    EXPECT_EQ(match.value().rig, rig);
    // Every model joint resolves to the joint that took its motion.
    // Every joint the model needs (and Unreal's scene root) resolves.
    const auto joints = resolve_joints(*renamed.skeleton, rig == "unreal" ? model_joint_names() : feature_joint_names(),
                                       match.value().names);
    EXPECT_TRUE(joints.ok()) << rig << ": " << joints.message();
    auto mapped = match_rig(*renamed.skeleton, rig);
    EXPECT_TRUE(mapped.ok()) << mapped.message();
  }
}

TEST(RigPresets, RenamedRigsHaveTheCapturesPositions) {
  const Clip clip = testing::load_sample("dataset-2_run_active_003");
  const GlobalPoses original = forward_kinematics(clip);
  for (const std::string& rig : kOtherRigs) {
    const Clip renamed = testing::clip_as_rig(clip, rig);
    const JointNameMap names = match_rig(*renamed.skeleton).value().names;
    const GlobalPoses poses = forward_kinematics(renamed);
    for (const char* joint : {"Hips", "Head", "Hand_L", "Toes_R"}) {
      const int a = clip.skeleton->find(joint), b = renamed.skeleton->find(names.user_name(joint));
      for (int f = 0; f < clip.frames; f += 11) {
        EXPECT_LT(length(original.position(f, a) - poses.position(f, b)), 1e-6) << rig << " " << joint;
      }
    }
  }
}

TEST(RigPresets, ANamedRigMustMatch) {
  const Clip mixamo = testing::clip_as_rig(testing::load_sample("dataset-2_walk_normal_001"), "mixamo");
  auto wrong = match_rig(*mixamo.skeleton, "unreal");
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.message().find("missing joints: pelvis"), std::string::npos) << wrong.message();
  auto unknown = match_rig(*mixamo.skeleton, "maya");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.status().code(), ErrorCode::kInvalidArgument);
}

TEST(RigPresets, ARigOfNoSchemeListsWhatTheClosestLacksAndWhatWasTried) {
  Clip clip = testing::load_sample("dataset-2_walk_normal_001");
  RawSkeleton raw = clip.skeleton->ToRaw();
  for (RawJoint& joint : raw.joints) {
    if (joint.name == "Toes_L") joint.name = "LeftToe";
    if (joint.name == "Foot_L") joint.name = "LeftAnkle";
  }
  clip.skeleton = std::make_shared<const Skeleton>(Skeleton::Build(raw).value());
  auto match = match_rig(*clip.skeleton);
  ASSERT_FALSE(match.ok());
  EXPECT_NE(match.message().find("missing joints: Foot_L, Toes_L (as a bandai-namco rig"), std::string::npos)
      << match.message();
  EXPECT_NE(match.message().find("mixamo, cmu, unreal, rigify, blender"), std::string::npos) << match.message();
}

TEST(RigPresets, Choices) {
  EXPECT_EQ(rig_choices(), "auto, bandai-namco, mixamo, cmu, unreal, rigify, blender");
  EXPECT_TRUE(is_rig_choice("rigify"));
  EXPECT_FALSE(is_rig_choice("maya"));
}

}  // namespace
}  // namespace motionstyle
