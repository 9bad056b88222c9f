#include "core/stylize/path_correction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace motionstyle {
namespace {

constexpr int kFrames = 60, kChannels = 4;

// Two windows: the request walks at a steady 1.0 forward; the prediction steps at 2 Hz (the
// rhythm f_delta reads as contacts) around 0.2, turns where it should not, and bobs up and down.
struct Windows {
  std::vector<float> predicted = std::vector<float>(2 * kFrames * kChannels, 0.f);
  std::vector<float> requested = std::vector<float>(2 * kFrames * kChannels, 0.f);
  float& p(int w, int t, int c) { return predicted[(w * kFrames + t) * kChannels + c]; }
  float& r(int w, int t, int c) { return requested[(w * kFrames + t) * kChannels + c]; }
};

double rhythm(int t) { return 0.3 * std::sin(2 * M_PI * 2.0 * t / 30.0); }

Windows walking() {
  Windows w;
  for (int k = 0; k < 2; ++k) {
    for (int t = 0; t < kFrames; ++t) {
      w.r(k, t, 2) = 1.0f;
      w.p(k, t, 2) = static_cast<float>(0.2 + rhythm(t));
      w.p(k, t, 3) = 0.1f;                                  // A turn nobody asked for.
      w.p(k, t, 1) = static_cast<float>(rhythm(t));          // Vertical: the style's own.
    }
  }
  return w;
}

TEST(PathCorrection, TheSlowPartFollowsTheRequestAndTheStepsStay) {
  Windows w = walking();
  const std::vector<float> vertical_before = w.predicted;
  keep_requested_path(w.predicted.data(), w.requested.data(), 2, kFrames);
  for (int k = 0; k < 2; ++k) {
    double forward = 0, yaw = 0;
    for (int t = 0; t < kFrames; ++t) {
      forward += w.p(k, t, 2);
      yaw += w.p(k, t, 3);
      // The 2 Hz rhythm is still there, around the requested speed.
      EXPECT_NEAR(w.p(k, t, 2), 1.0 + rhythm(t), 0.05) << "window " << k << " frame " << t;
      EXPECT_FLOAT_EQ(w.p(k, t, 1), vertical_before[(k * kFrames + t) * kChannels + 1]);
    }
    EXPECT_NEAR(forward / kFrames, 1.0, 0.01);
    EXPECT_NEAR(yaw / kFrames, 0.0, 0.01);
  }
}

TEST(PathCorrection, APredictionThatIsTheRequestIsLeftAlone) {
  Windows w = walking();
  w.requested = w.predicted;
  const std::vector<float> before = w.predicted;
  keep_requested_path(w.predicted.data(), w.requested.data(), 2, kFrames);
  for (size_t i = 0; i < before.size(); ++i) EXPECT_NEAR(w.predicted[i], before[i], 1e-6);
}

TEST(PathCorrection, AStandingPredictionOfABackwardWalkWalksBackward) {
  Windows w;
  for (int t = 0; t < kFrames; ++t) {
    w.r(0, t, 2) = static_cast<float>(-0.8 + rhythm(t));
    w.r(1, t, 2) = static_cast<float>(-0.8 + rhythm(t));
  }
  keep_requested_path(w.predicted.data(), w.requested.data(), 2, kFrames);
  double forward = 0;
  for (int t = 0; t < kFrames; ++t) forward += w.p(0, t, 2);
  EXPECT_NEAR(forward / kFrames, -0.8, 0.02);
}

}  // namespace
}  // namespace motionstyle
