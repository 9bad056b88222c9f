#include "core/motion/windows.h"

#include <gtest/gtest.h>

#include <cmath>

namespace motionstyle {
namespace {

TEST(WindowPlan, WeightsOfCoveringWindowsSumToOne) {
  for (int frames : {1, 30, 60, 61, 100, 119, 450, 1801}) {
    const WindowPlan plan(frames, 60, 15);
    std::vector<float> sum(frames, 0.f);
    for (int k = 0; k < plan.count(); ++k) {
      for (int i = 0; i < plan.window(); ++i) {
        if (plan.start(k) + i < frames) sum[plan.start(k) + i] += plan.weight(k, i);
      }
    }
    for (int f = 0; f < frames; ++f) ASSERT_NEAR(sum[f], 1.f, 1e-5) << frames << " " << f;
    EXPECT_EQ(plan.start(plan.count() - 1) + plan.window() >= frames, true);
  }
}

TEST(WindowPlan, OverlapIsNeverSmallerThanAsked) {
  const WindowPlan plan(1000, 60, 20);
  for (int k = 1; k < plan.count(); ++k) {
    EXPECT_LE(plan.start(k) - plan.start(k - 1), 40);
    EXPECT_GT(plan.start(k), plan.start(k - 1));
  }
  EXPECT_EQ(plan.start(plan.count() - 1), 1000 - 60);
}

TEST(WindowPlan, ExtractThenBlendReproducesTheSignal) {
  const int frames = 250, dim = 3;
  std::vector<float> signal(frames * dim);
  for (int f = 0; f < frames; ++f)
    for (int d = 0; d < dim; ++d) signal[f * dim + d] = std::sin(0.1f * f + d);
  const WindowPlan plan(frames, 60, 20);
  std::vector<float> window(60 * dim), out(frames * dim, 0.f);
  for (int k = 0; k < plan.count(); ++k) {
    plan.extract(signal.data(), dim, k, window.data());
    plan.accumulate(window.data(), dim, k, out.data());
  }
  for (size_t i = 0; i < signal.size(); ++i) ASSERT_NEAR(out[i], signal[i], 1e-5);
}

TEST(WindowPlan, ShortClipIsPaddedWithItsEdgeAndTrimmed) {
  const int frames = 19, dim = 1;
  std::vector<float> signal(frames);
  for (int f = 0; f < frames; ++f) signal[f] = static_cast<float>(f);
  const WindowPlan plan(frames, 60, 20);
  ASSERT_EQ(plan.count(), 1);
  std::vector<float> window(60), out(frames, 0.f);
  plan.extract(signal.data(), dim, 0, window.data());
  EXPECT_EQ(window[59], 18.f);
  EXPECT_EQ(plan.weight(0, 40), 0.f);
  plan.accumulate(window.data(), dim, 0, out.data());
  EXPECT_EQ(out, signal);
}

}  // namespace
}  // namespace motionstyle
