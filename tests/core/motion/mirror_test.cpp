#include "core/motion/mirror.h"

#include <gtest/gtest.h>

#include "core/motion/contacts.h"
#include "core/motion/kinematics.h"
#include "test_support.h"

namespace motionstyle {
namespace {

TEST(Mirror, SwapsSidesByName) {
  EXPECT_EQ(mirrored_joint_name("Foot_L"), "Foot_R");
  EXPECT_EQ(mirrored_joint_name("UpperArm_R"), "UpperArm_L");
  EXPECT_EQ(mirrored_joint_name("LeftUpLeg"), "RightUpLeg");
  EXPECT_EQ(mirrored_joint_name("mixamorig:RightHand"), "mixamorig:LeftHand");
  EXPECT_EQ(mirrored_joint_name("L_knee"), "R_knee");
  EXPECT_EQ(mirrored_joint_name("Spine"), "Spine");
  EXPECT_EQ(mirrored_joint_name("joint_Root"), "joint_Root");
  EXPECT_EQ(mirrored_joint_name("hand.l"), "hand.r");
}

TEST(Mirror, ReflectsEveryJointPositionAcrossTheYZPlane) {
  for (const char* name : {"dataset-2_walk-turn-left_exhausted_004",
                           "dataset-2_raise-up-left-hand_masculine_001"}) {
    const Clip clip = testing::load_sample(name);
    const Clip mirrored = mirror(clip);
    const GlobalPoses g = forward_kinematics(clip);
    const GlobalPoses m = forward_kinematics(mirrored);
    const Skeleton& sk = *clip.skeleton;
    for (int f = 0; f < g.frames; f += 5) {
      for (int j = 0; j < sk.joint_count(); ++j) {
        const int partner = sk.find(mirrored_joint_name(sk.joint(j).name));
        const Vec3 p = g.position(f, j);
        EXPECT_LT(length(m.position(f, partner) - Vec3{-p.x, p.y, p.z}), 0.5)
            << name << " " << sk.joint(j).name << " frame " << f;
      }
    }
  }
}

TEST(Mirror, MatchesThePartnersOrientationOnASymmetricPose) {
  // In a walk, the mirrored left hand's world orientation resembles the right hand's own,
  // which only holds if the bone twist was mirrored the right way.
  const Clip clip = testing::load_sample("dataset-2_wave-both-hands_feminine_005");
  const Clip mirrored = mirror(clip);
  const GlobalPoses g = forward_kinematics(clip);
  const GlobalPoses m = forward_kinematics(mirrored);
  const Skeleton& sk = *clip.skeleton;
  for (const char* joint : {"Hand_R", "LowerArm_R", "Foot_R", "Toes_R"}) {
    const int j = sk.find(joint);
    double mean_angle = 0;
    for (int f = 0; f < g.frames; ++f) mean_angle += angle_between(m.rotation(f, j), g.rotation(f, j));
    mean_angle /= g.frames;
    EXPECT_LT(mean_angle, 0.8) << joint;  // Far below the pi a flipped twist would give.
  }
}

TEST(Mirror, TwiceIsIdentity) {
  const Clip clip = testing::load_sample("dataset-2_walk_youthful_007");
  const Clip twice = mirror(mirror(clip));
  const PoseSequence a = decode_poses(clip);
  const PoseSequence b = decode_poses(twice);
  for (size_t i = 0; i < a.rotations.size(); ++i) {
    ASSERT_LT(angle_between(a.rotations[i], b.rotations[i]), 1e-6);
    ASSERT_LT(length(a.translations[i] - b.translations[i]), 1e-6);
  }
}

TEST(Mirror, SwapsFootContacts) {
  const Clip clip = testing::load_sample("dataset-2_walk_normal_001");
  const BodyJoints body = BodyJoints::Resolve(*clip.skeleton).value();
  const ContactLabels original = detect_contacts(forward_kinematics(clip), body, clip.frame_time);
  const Clip mirrored = mirror(clip);
  const ContactLabels swapped = detect_contacts(forward_kinematics(mirrored), body, clip.frame_time);
  int agree = 0;
  for (size_t f = 0; f < original.size(); ++f) {
    agree += original[f][0] == swapped[f][1] && original[f][1] == swapped[f][0];
  }
  EXPECT_GT(agree, 0.97 * original.size());
}

}  // namespace
}  // namespace motionstyle
