#include "core/motion/resample.h"

#include <gtest/gtest.h>

#include "core/motion/kinematics.h"
#include "test_support.h"

namespace motionstyle {
namespace {

double worst_position_error(const Clip& a, const Clip& b) {
  const GlobalPoses ga = forward_kinematics(a);
  const GlobalPoses gb = forward_kinematics(b);
  double worst = 0;
  for (size_t i = 0; i < ga.positions.size(); ++i) {
    worst = std::max(worst, length(ga.positions[i] - gb.positions[i]));
  }
  return worst;
}

TEST(Resample, KeepsTheDurationAtAnyRate) {
  const Clip clip = testing::load_sample("dataset-2_walk_normal_001");
  const double duration = (clip.frames - 1) * clip.frame_time;
  for (double fps : {24.0, 25.0, 60.0, 120.0}) {
    const Clip out = resample(clip, 1.0 / fps);
    EXPECT_NEAR(out.fps(), fps, 1e-9);
    EXPECT_NEAR((out.frames - 1) * out.frame_time, duration, out.frame_time);
    EXPECT_EQ(out.skeleton, clip.skeleton);
  }
}

TEST(Resample, UpAndBackDownReproducesTheClip) {
  const Clip clip = testing::load_sample("dataset-2_run_active_003");
  const Clip there = resample(clip, 1.0 / 120.0);
  const Clip back = resample(there, clip.frame_time);
  ASSERT_EQ(back.frames, clip.frames);
  // 0.0333333 s is not exactly 1/30 s: the round trip drifts by far under a millimetre.
  EXPECT_LT(worst_position_error(clip, back), 0.01);
}

TEST(Resample, HalfwaySampleLiesBetweenNeighbours) {
  const Clip clip = testing::load_sample("dataset-2_walk_normal_001");
  const Clip doubled = resample(clip, clip.frame_time / 2);
  const GlobalPoses g = forward_kinematics(clip);
  const GlobalPoses d = forward_kinematics(doubled);
  const int hips = clip.skeleton->find("Hips");
  for (int f = 0; f + 1 < clip.frames; f += 11) {
    const Vec3 mid = lerp(g.position(f, hips), g.position(f + 1, hips), 0.5);
    EXPECT_LT(length(d.position(2 * f + 1, hips) - mid), 1e-6);
  }
}

}  // namespace
}  // namespace motionstyle
