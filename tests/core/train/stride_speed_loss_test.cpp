#include <gtest/gtest.h>

#include <cmath>

#include "core/train/stride_speed_loss.h"

namespace motionstyle {
namespace {

constexpr int kFrames = 30;

// [1, T, 4] hip velocity walking along z at `speed` cm per frame, pulsing by `pulse` twice a
// window (two steps), with `phase` shifting the pulse.
torch::Tensor walk(double speed, double pulse, double phase = 0) {
  torch::Tensor hip = torch::zeros({1, kFrames, 4});
  for (int t = 0; t < kFrames; ++t) {
    hip[0][t][2] = speed * (1 + pulse * std::sin(4 * M_PI * t / kFrames + phase));
    hip[0][t][1] = 0.3 * std::cos(4 * M_PI * t / kFrames);  // The bounce: not a ground channel.
  }
  return hip;
}

TEST(GroundSpeed, ReadsTheGroundChannelsOnly) {
  torch::Tensor hip = torch::zeros({1, 2, 4});
  hip[0][0][0] = 3;
  hip[0][0][2] = 4;
  hip[0][1][1] = 9;  // Vertical.
  hip[0][1][3] = 9;  // Yaw rate.
  const torch::Tensor speed = ground_speed(hip);
  EXPECT_NEAR(speed[0][0].item<float>(), 5.f, 1e-3);
  EXPECT_NEAR(speed[0][1].item<float>(), 0.f, 1e-2);
}

TEST(StrideSpeedLoss, IsZeroForTheStylesProfileAtAnyMeanSpeed) {
  const torch::Tensor style = walk(4, 0.3);
  // Twice as fast (the content's path is longer), the same pacing.
  EXPECT_NEAR(stride_speed_loss(walk(8, 0.3), style, walk(8, 0)).item<float>(), 0.f, 1e-6);
}

TEST(StrideSpeedLoss, GrowsWithTheDifferenceInPacingAndReachesTheOutputOnly) {
  const torch::Tensor style = walk(4, 0.3);
  torch::Tensor steady = walk(4, 0).requires_grad_(true);
  torch::Tensor off_phase = walk(4, 0.3, M_PI);
  const torch::Tensor loss = stride_speed_loss(steady, style, walk(4, 0));
  EXPECT_GT(loss.item<float>(), 0.03f);  // Half of 0.3 squared.
  EXPECT_GT(stride_speed_loss(off_phase, style, walk(4, 0)).item<float>(), loss.item<float>());
  loss.backward();
  EXPECT_GT(steady.grad().abs().sum().item<float>(), 0.f);
}

TEST(StrideSpeedLoss, LeavesOutPairsWhereTheContentOrTheStyleStands) {
  const torch::Tensor style = torch::cat({walk(4, 0.3), walk(0.2, 0.3)});
  const torch::Tensor content = torch::cat({walk(0.2, 0), walk(4, 0)});
  // Neither pair moves on both sides: nothing to pace, whatever the output does.
  EXPECT_EQ(stride_speed_loss(torch::cat({walk(4, 0), walk(4, 0)}), style, content).item<float>(), 0.f);
  // One pair that does: the mean over that pair alone.
  const torch::Tensor moving_content = torch::cat({walk(4, 0), walk(4, 0)});
  const float both = stride_speed_loss(torch::cat({walk(4, 0), walk(4, 0)}), style, moving_content).item<float>();
  const float first = stride_speed_loss(walk(4, 0), walk(4, 0.3), walk(4, 0)).item<float>();
  EXPECT_NEAR(both, first, 1e-6);
}

}  // namespace
}  // namespace motionstyle
