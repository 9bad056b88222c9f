#include "core/motion/gait_loop.h"

#include <gtest/gtest.h>

namespace motionstyle {
namespace {

// Labels of a walk of `frames` frames: the left foot down for 18 frames of every 32 from
// `phase` on, the right half a cycle later.
ContactLabels walk_labels(int frames, int phase) {
  ContactLabels labels(static_cast<size_t>(frames), {0, 0});
  for (int f = 0; f < frames; ++f) {
    const int t = ((f - phase) % 32 + 32) % 32;
    labels[f][0] = t < 18;
    labels[f][1] = (t + 16) % 32 < 18;
  }
  return labels;
}

// A steady hip velocity (one channel) of `frames` frames.
std::vector<float> steady(int frames) { return std::vector<float>(static_cast<size_t>(frames), 1.0f); }

TEST(GaitLoop, RepeatsWholeStridesFromOneFootsTouchDownToItsLast) {
  // 90 frames; the left foot touches down at 10, 42 and 74, the right at 26 and 58 (and 90).
  const ContactLabels labels = walk_labels(90, 10);
  const std::vector<int> frames = gait_looped_frames(labels, steady(90), 1, 200);
  ASSERT_EQ(frames.size(), 200u);
  for (int f = 0; f < 74; ++f) EXPECT_EQ(frames[f], f);  // The clip itself, to the last touch-down.
  // Then 10 ... 73 again and again: each repeat starts on a left touch-down.
  for (int f = 74; f < 200; ++f) EXPECT_EQ(frames[f], 10 + (f - 74) % 64) << f;
  // So the stepping goes on in phase: the looped labels are the walk's own, every frame.
  const ContactLabels longer = walk_labels(200, 10);
  for (int f = 0; f < 200; ++f) EXPECT_EQ(labels[frames[f]], longer[f]) << f;
}

TEST(GaitLoop, AClipWithoutAWholeStrideRepeatsWhole) {
  const ContactLabels standing(40, {1, 1});
  const std::vector<int> frames = gait_looped_frames(standing, steady(40), 1, 100);
  for (int f = 0; f < 100; ++f) EXPECT_EQ(frames[f], f % 40);
  // Shorter than what is asked of it: the clip as it is.
  const std::vector<int> shorter = gait_looped_frames(walk_labels(90, 10), steady(90), 1, 50);
  for (int f = 0; f < 50; ++f) EXPECT_EQ(shorter[f], f);
}

TEST(GaitLoop, AFlickerOfTheLabelsIsNoTouchDown) {
  ContactLabels labels = walk_labels(90, 10);
  labels[5][0] = 1;  // One frame down in the left foot's swing before its first touch-down (10).
  const std::vector<int> frames = gait_looped_frames(labels, steady(90), 1, 120);
  EXPECT_EQ(frames[74], 10);  // Looped back to 10, as without the flicker.
}

TEST(GaitLoop, AClipThatSetsOffIsLoopedWhereItsStrideIsSteady) {
  // The hips speed up over the first stride (to frame 42) and then keep their pace: looped from
  // the left foot's first touch-down (10), each repeat would start slow again.
  std::vector<float> hip(90);
  for (int f = 0; f < 90; ++f) hip[f] = f < 42 ? 0.5f + 0.5f * f / 42 : 1.0f;
  const ContactLabels labels = walk_labels(90, 10), longer = walk_labels(300, 10);
  const std::vector<int> frames = gait_looped_frames(labels, hip, 1, 300);
  for (int f = 0; f < 300; ++f) {
    EXPECT_EQ(labels[frames[f]], longer[f]) << f;  // Stepping in phase, every frame.
    if (f >= 90) {
      EXPECT_EQ(hip[frames[f]], 1.0f) << f;  // Past the clip, its steady stride only.
    }
  }
  for (int f = 0; f < 74; ++f) EXPECT_EQ(frames[f], f);  // The clip itself first.
}

}  // namespace
}  // namespace motionstyle
