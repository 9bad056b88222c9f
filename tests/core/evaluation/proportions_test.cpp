#include "core/evaluation/proportions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/motion/analysis.h"
#include "core/motion/features.h"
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

// The engine sees a user's rig on the capture's bone lengths (core/motion/rig_proportions.h):
// limbs 10% shorter must come back as the capture's own pose, joint for joint about the hips.
TEST(Proportions, MovedOntoTheCapturesRigShorterLimbsGiveTheCapturesPose) {
  const Clip clip = testing::load_sample("dataset-2_walk_normal_001");
  const RigProportions capture = rig_proportions(*clip.skeleton).value();
  for (const double limbs : {0.9, 1.1}) {
    const Clip other = with_proportions(clip, 1.0, limbs);
    const double scale = capture.hip_height / hip_height(*other.skeleton).value();
    EXPECT_NEAR(scale, 1.0 / limbs, 1e-9);
    auto seen = analyse_clip(other, {}, {}, scale, &capture), own = analyse_clip(clip);
    ASSERT_TRUE(seen.ok() && own.ok());
    const std::vector<int> joints = resolve_joints(*clip.skeleton, feature_joint_names()).value();
    const int hips = clip.skeleton->find("Hips");
    double largest = 0;
    for (int f = 0; f < own.value().poses.frames; ++f) {
      for (const int j : joints) {
        const Vec3 a = seen.value().poses.position(f, j) - seen.value().poses.position(f, hips);
        const Vec3 b = own.value().poses.position(f, j) - own.value().poses.position(f, hips);
        largest = std::max(largest, length(a - b));
      }
    }
    EXPECT_LT(largest, 1e-6) << "limbs x" << limbs;
    // Without the move, the scale alone leaves the trunk 1/limbs as long.
    auto scaled_only = analyse_clip(other, {}, {}, scale);
    const int head = clip.skeleton->find("Head");
    const double trunk = length(own.value().poses.position(0, head) - own.value().poses.position(0, hips));
    const double scaled_trunk =
        length(scaled_only.value().poses.position(0, head) - scaled_only.value().poses.position(0, hips));
    EXPECT_GT(std::fabs(scaled_trunk - trunk), 3.0);
  }
}

}  // namespace
}  // namespace motionstyle
