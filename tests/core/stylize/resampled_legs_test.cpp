#include "core/stylize/resampled_legs.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/motion/kinematics.h"
#include "core/motion/resample.h"
#include "test_support.h"

namespace motionstyle {
namespace {

// Largest distance (cm) of each ankle of `fine` (a clip at a multiple of `coarse`'s rate) from
// `coarse`'s ankle at the same time, interpolated between its frames.
double largest_ankle_detour(const Clip& coarse, const Clip& fine, const BodyJoints& body) {
  const GlobalPoses a = forward_kinematics(coarse), b = forward_kinematics(fine);
  const double per_frame = fine.frame_time / coarse.frame_time;
  double worst = 0;
  for (int f = 0; f < fine.frames; ++f) {
    const double at = std::min(f * per_frame, static_cast<double>(coarse.frames - 1));
    const int before = static_cast<int>(at), after = std::min(before + 1, coarse.frames - 1);
    const double u = at - before;
    for (const int ankle : {body.ankle_left, body.ankle_right}) {
      const Vec3 expected = a.position(before, ankle) * (1 - u) + a.position(after, ankle) * u;
      worst = std::max(worst, length(b.position(f, ankle) - expected));
    }
  }
  return worst;
}

TEST(ResampledLegs, AnkleFollowsTheModelsFramesBetweenThemWithTheFootTurnedAsItWas) {
  const Clip walk = testing::load_sample("dataset-2_walk_normal_001");
  const BodyJoints body = BodyJoints::Resolve(*walk.skeleton).value();
  const Clip interpolated = resample(walk, 1.0 / 120);
  Clip kept = interpolated;
  keep_ankle_paths_between_frames(walk, body, &kept);
  ASSERT_EQ(kept.frames, interpolated.frames);
  // Joint by joint, the ankles leave the path between the 30 fps frames; kept, they are on it.
  EXPECT_GT(largest_ankle_detour(walk, interpolated, body), 0.3);
  EXPECT_LT(largest_ankle_detour(walk, kept, body), 0.01);
  // The feet turn as interpolated, and everything above the legs stays.
  const GlobalPoses before = forward_kinematics(interpolated), after = forward_kinematics(kept);
  const int head = walk.skeleton->find("Head");
  for (int f = 0; f < kept.frames; ++f) {
    for (const int ankle : {body.ankle_left, body.ankle_right}) {
      EXPECT_LT(angle_between(before.rotation(f, ankle), after.rotation(f, ankle)), 1e-6) << f;
    }
    EXPECT_LT(length(before.position(f, head) - after.position(f, head)), 1e-6);
  }
}

}  // namespace
}  // namespace motionstyle
