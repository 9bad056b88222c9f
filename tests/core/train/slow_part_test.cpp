#include "core/train/slow_part.h"

#include <gtest/gtest.h>

#include <cmath>

namespace motionstyle {
namespace {

TEST(SlowPart, KeepsAConstantToTheWindowsEnds) {
  const torch::Tensor constant = torch::full({2, 60, 4}, 3.0f);
  EXPECT_TRUE(torch::allclose(slow_part(constant, 16.0), constant, 1e-5, 1e-5));
}

TEST(SlowPart, RemovesAStridesRhythmAndKeepsADrift) {
  // A sway at a stride's period (30 frames, 1 Hz) on top of a slow drift, over 4 s.
  const torch::Tensor t = torch::arange(120, torch::kFloat32).view({1, 120, 1});
  const torch::Tensor drift = 0.02 * t;
  const torch::Tensor sway = torch::sin(t * (2 * M_PI / 30.0));
  const torch::Tensor slow = slow_part(drift + sway, 16.0);
  // Where the kernel (3 sigma, 48 frames either side) lies whole: the sway's gain there is
  // exp(-(2 pi 16 / 30)^2 / 2) = 0.004, and a straight drift passes unchanged.
  const torch::Tensor middle = slow.slice(1, 50, 70) - drift.slice(1, 50, 70);
  EXPECT_LT(middle.abs().max().item<double>(), 0.01);
}

TEST(SlowPart, PassesGradients) {
  torch::manual_seed(1);
  const torch::Tensor x = torch::randn({1, 60, 2}, torch::TensorOptions().requires_grad(true));
  slow_part(x, 16.0).sum().backward();
  ASSERT_TRUE(x.grad().defined());
  EXPECT_GT(x.grad().abs().sum().item<double>(), 0.0);
}

}  // namespace
}  // namespace motionstyle
