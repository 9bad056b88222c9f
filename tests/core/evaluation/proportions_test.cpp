#include "core/evaluation/proportions.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/motion/kinematics.h"
#include "test_support.h"

namespace motionstyle {
namespace {

GlobalPoses world_of(const Clip& clip) { return forward_kinematics(*clip.skeleton, decode_poses(clip)); }

double lowest(const GlobalPoses& poses, int joint) {
  double y = 1e9;
  for (int f = 0; f < poses.frames; ++f) y = std::min(y, poses.position(f, joint).y);
  return y;
}

TEST(Proportions, ScalingTheBodyScalesEveryWorldPosition) {
  const Clip clip = testing::load_sample("dataset-2_walk_normal_001");
  const Clip small = with_proportions(clip, 0.85, 1.0);
  const GlobalPoses before = world_of(clip), after = world_of(small);
  ASSERT_EQ(before.positions.size(), after.positions.size());
  for (size_t i = 0; i < before.positions.size(); i += 97) {
    EXPECT_NEAR(after.positions[i].x, 0.85 * before.positions[i].x, 1e-6);
    EXPECT_NEAR(after.positions[i].y, 0.85 * before.positions[i].y, 1e-6);
    EXPECT_NEAR(after.positions[i].z, 0.85 * before.positions[i].z, 1e-6);
  }
  EXPECT_NEAR(hip_height(*small.skeleton).value(), 0.85 * hip_height(*clip.skeleton).value(), 1e-9);
}

TEST(Proportions, LongerLimbsKeepTheSpineAndTheFeetOnTheFloor) {
  const Clip clip = testing::load_sample("dataset-2_walk_normal_001");
  const Clip tall = with_proportions(clip, 1.0, 1.1);
  EXPECT_NEAR(hip_height(*tall.skeleton).value(), 1.1 * hip_height(*clip.skeleton).value(), 1e-9);
  const GlobalPoses before = world_of(clip), after = world_of(tall);
  const int hips = clip.skeleton->find("Hips"), head = clip.skeleton->find("Head");
  const int toes = clip.skeleton->find("Toes_L"), hand = clip.skeleton->find("Hand_L");
  const int elbow = clip.skeleton->find("LowerArm_L");
  ASSERT_GE(std::min({hips, head, toes, hand, elbow}), 0);
  EXPECT_NEAR(length(after.position(0, head) - after.position(0, hips)),
              length(before.position(0, head) - before.position(0, hips)), 1e-6);
  EXPECT_NEAR(length(after.position(0, hand) - after.position(0, elbow)),
              1.1 * length(before.position(0, hand) - before.position(0, elbow)), 1e-6);
  // Raised by the longer legs' extra length, the toes come down where they did, within the
  // knee's bend.
  EXPECT_NEAR(lowest(after, toes), lowest(before, toes), 1.5);
  EXPECT_GT(after.position(0, hips).y, before.position(0, hips).y + 3.0);
}

}  // namespace
}  // namespace motionstyle
