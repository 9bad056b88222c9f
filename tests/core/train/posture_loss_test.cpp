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

TEST(PostureLoss, WeighsTheSpreadsAgainstTheMeans) {
  const torch::Tensor a = torch::zeros({1, 2, kJoints, 3});
  torch::Tensor spread_off = torch::zeros({1, 2, kJoints, 3}), mean_off = torch::zeros({1, 2, kJoints, 3});
  spread_off[0][1].fill_(5.f);  // The spreads 5 cm off, the means right.
  mean_off[0][0].fill_(5.f);
  const torch::Tensor found = torch::ones({1});
  // Weight 1: half the statistics 5 cm off, 0.25 in tens of cm.
  EXPECT_FLOAT_EQ(posture_loss(a, spread_off, found).item<float>(), 0.25f);
  EXPECT_FLOAT_EQ(posture_loss(a, spread_off, found, 3.0).item<float>(), 0.25f * 1.5f);
  EXPECT_FLOAT_EQ(posture_loss(a, mean_off, found, 3.0).item<float>(), 0.25f * 0.5f);
  // Every statistic off alike: the same as weight 1, whatever the weight.
  EXPECT_FLOAT_EQ(posture_loss(a, spread_off + mean_off, found, 3.0).item<float>(), 0.5f);
}

TEST(WithinGroupSpread, PoolsTheSpreadAboutEachGroupsOwnMean) {
  // Two groups far apart (0 and 100 cm) whose members differ by +-3 cm: the spread between
  // groups must not count. Pooled: 4 windows, 2 means, sum of squares 4 * 9 -> sqrt(36 / 2).
  torch::Tensor s = torch::zeros({4, 2, kJoints, 3});
  s[0].fill_(-3.f);
  s[1].fill_(3.f);
  s[2].fill_(97.f);
  s[3].fill_(103.f);
  s.select(3, 2).fill_(5.f);  // One axis never varies: floored.
  const torch::Tensor units = within_group_spread(s, torch::tensor({7, 7, 2, 2}, torch::kInt64), 1.0);
  EXPECT_EQ(units.sizes(), (std::vector<int64_t>{1, 2, kJoints, 3}));
  EXPECT_NEAR(units[0][1][4][0].item<float>(), std::sqrt(18.f), 1e-5);
  EXPECT_FLOAT_EQ(units[0][0][0][2].item<float>(), 1.f);
}

TEST(GaussianPostureLoss, SquaresEachStatisticInItsOwnUnit) {
  const torch::Tensor a = torch::zeros({2, 2, kJoints, 3});
  torch::Tensor b = torch::full({2, 2, kJoints, 3}, 4.f);
  b[1].fill_(50.f);  // Not found: must not count.
  torch::Tensor units = torch::full({1, 2, kJoints, 3}, 2.f);
  const torch::Tensor found = torch::tensor({1.f, 0.f});
  EXPECT_FLOAT_EQ(gaussian_posture_loss(a, b, found, units).item<float>(), 4.f);
  units[0][0][0][0] = 4.f;  // One statistic of 126 in a unit twice as large: it counts a quarter.
  EXPECT_NEAR(gaussian_posture_loss(a, b, found, units).item<float>(), 4.f - 3.f / 126.f, 1e-5);
}

}  // namespace
}  // namespace motionstyle
