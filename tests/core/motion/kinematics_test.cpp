#include "core/motion/kinematics.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace motionstyle {
namespace {

TEST(ForwardKinematics, BonesKeepTheirLengthsOnRealClips) {
  for (const std::string& name : testing::sample_names()) {
    const Clip clip = testing::load_sample(name);
    const Skeleton& sk = *clip.skeleton;
    const PoseSequence poses = decode_poses(clip);
    const GlobalPoses g = forward_kinematics(sk, poses);
    for (int f = 0; f < g.frames; f += 17) {
      for (int j = 0; j < sk.joint_count(); ++j) {
        const int p = sk.joint(j).parent;
        if (p < 0) continue;
        EXPECT_NEAR(length(g.position(f, j) - g.position(f, p)),
                    length(poses.translation(f, j)), 1e-6);
      }
    }
  }
}

TEST(ForwardKinematics, StandingCharacterIsUpright) {
  const Clip clip = testing::load_sample("dataset-2_wave-both-hands_feminine_005");
  const GlobalPoses g = forward_kinematics(clip);
  const Skeleton& sk = *clip.skeleton;
  const double head = g.position(0, sk.find("Head")).y;
  const double hips = g.position(0, sk.find("Hips")).y;
  const double toe = g.position(0, sk.find("Toes_L")).y;
  EXPECT_GT(head, hips + 30);
  EXPECT_GT(hips, toe + 60);
  EXPECT_LT(toe, 10);
}

}  // namespace
}  // namespace motionstyle
