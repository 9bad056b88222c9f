#include <gtest/gtest.h>

#include "core/train/posture_loss.h"

namespace motionstyle {
namespace {

constexpr int kJoints = 21;
constexpr int kDimension = kJoints * kFeaturesPerJoint;

TEST(PostureMeasure, ReadsMeanAndSpreadOfLocalPositionsInCm) {
  // Every feature normalised as (x - 10) / 2; only positions are read.
  const PostureMeasure measure(NormalizationStats(std::vector<float>(kDimension, 10.f), std::vector<float>(kDimension, 2.f)));
  torch::Tensor features = torch::zeros({1, 4, kDimension});
  // Joint 3's height alternates 10 and 14 cm; its velocity columns carry noise that must not count.
  const int height = 3 * kFeaturesPerJoint + 1;
  for (int f = 0; f < 4; ++f) features[0][f][height] = static_cast<float>(f % 2) * 2.f;
  features.narrow(2, 3 * kFeaturesPerJoint + 9, 3).normal_();
  const torch::Tensor s = measure.statistics(features);
  EXPECT_EQ(s.sizes(), (std::vector<int64_t>{1, 2, kJoints, 3}));
  EXPECT_FLOAT_EQ(s[0][0][3][1].item<float>(), 12.f);  // Mean height.
  EXPECT_FLOAT_EQ(s[0][1][3][1].item<float>(), 2.f);   // Spread.
  EXPECT_FLOAT_EQ(s[0][0][3][0].item<float>(), 10.f);
  EXPECT_FLOAT_EQ(s[0][1][3][0].item<float>(), 0.f);
}

TEST(PostureLoss, AveragesOverFoundWindowsInTensOfCm) {
  const torch::Tensor a = torch::zeros({2, 2, kJoints, 3});
  torch::Tensor b = torch::zeros({2, 2, kJoints, 3});
  b[0].fill_(5.f);   // 5 cm off everywhere.
  b[1].fill_(50.f);  // Not found: must not count.
  const torch::Tensor loss = posture_loss(a, b, torch::tensor({1.f, 0.f}));
  EXPECT_FLOAT_EQ(loss.item<float>(), 0.5f);
  EXPECT_FLOAT_EQ(posture_loss(a, b, torch::zeros({2})).item<float>(), 0.f);
}

}  // namespace
}  // namespace motionstyle
