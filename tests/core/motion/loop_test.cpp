#include "core/motion/loop.h"

#include <gtest/gtest.h>

#include "core/motion/kinematics.h"
#include "test_support.h"

namespace motionstyle {
namespace {

// One stride of a real walk, cut where the pose comes back nearest to where it began, and its
// last frame a copy of its first moved on by the stride (as game loops are cut).
Clip walk_cycle(const char* sample = "dataset-2_walk_normal_001", int start = 60, int shortest = 20, int longest = 45) {
  const Clip walk = testing::load_sample(sample);
  const GlobalPoses poses = forward_kinematics(walk);
  const int hips = walk.skeleton->find("Hips");
  const auto distance = [&](int a, int b) {
    double sum = 0;
    for (int j = hips; j < poses.joints; ++j) {  // The hips and the body below them.
      sum += length((poses.position(a, j) - poses.position(a, hips)) - (poses.position(b, j) - poses.position(b, hips)));
    }
    return sum / (poses.joints - hips);
  };
  int best_end = 0;
  for (int end = start + shortest; end < start + longest; ++end) {
    if (best_end == 0 || distance(start, end) < distance(start, best_end)) best_end = end;
  }
  Clip cycle = walk;
  cycle.frames = best_end - start + 1;
  cycle.values.assign(walk.frame(start), walk.frame(best_end + 1));
  return cycle;
}

// A run's cycle cut one frame short of its first pose, as a game's run loop is (Xbot's 0.71 s
// run): a run's frame-to-frame change (6 cm) is past the 4% of the hip height that a walk's
// ends meet within, so its ends meet within the clip's own frame-to-frame change too.
TEST(Loop, ARunCycleCutAFrameShortLoopsAndHalfACycleDoesNot) {
  Clip cycle = walk_cycle("dataset-2_run_active_003", 30, 15, 30);
  cycle.frames -= 1;  // The last frame, the first pose again, left off.
  cycle.values.resize(static_cast<size_t>(cycle.frames) * cycle.stride());
  ASSERT_LT(cycle.frames * cycle.frame_time, 1.0);
  EXPECT_TRUE(find_loop(cycle).has_value());
  Clip half = cycle;
  half.frames = cycle.frames / 2;
  half.values.resize(static_cast<size_t>(half.frames) * half.stride());
  EXPECT_FALSE(find_loop(half).has_value());
}

TEST(Loop, AWalkCycleLoopsAndAWalkDoesNot) {
  const Clip cycle = walk_cycle();
  const auto loop = find_loop(cycle);
  ASSERT_TRUE(loop);
  EXPECT_GE(loop->frames, cycle.frames - 1);
  EXPECT_GT(length(loop->travel), 50.0);  // A stride of a walk: about a metre.
  EXPECT_EQ(loop->travel.y, 0.0);
  EXPECT_FALSE(find_loop(testing::load_sample("dataset-2_walk_normal_001")));
  EXPECT_FALSE(find_loop(testing::load_sample("dataset-2_run_active_003")));
}

TEST(Loop, ACycleRepeatedAndCutAgainIsTheCycleAndItsEndsMeet) {
  Clip cycle = walk_cycle();
  // Its last frame the first again, moved on by the stride.
  auto loop = find_loop(cycle);
  ASSERT_TRUE(loop);
  const Clip repeated = repeat_loop(cycle, *loop, 4);
  EXPECT_EQ(repeated.frames, 4 * loop->frames);
  // The repeats go on along the path: the hips of repeat 2 are two strides on.
  const GlobalPoses a = forward_kinematics(cycle), r = forward_kinematics(repeated);
  const int hips = cycle.skeleton->find("Hips");
  const Vec3 moved = r.position(2 * loop->frames, hips) - a.position(0, hips);
  EXPECT_NEAR(moved.x, 2 * loop->travel.x, 1e-6);
  EXPECT_NEAR(moved.z, 2 * loop->travel.z, 1e-6);
  const Clip cut = cut_cycle(repeated, *loop, 1);
  EXPECT_EQ(cut.frames, loop->last_repeats_first ? loop->frames + 1 : loop->frames);
  const GlobalPoses c = forward_kinematics(cut);
  // Not restyled, the cut cycle is the cycle, within the seam's easing and, where the cycle is
  // open (its last frame near its first but not a copy, as here), a frame's motion: an open
  // cycle is cut closed (AnOpenCycleIsCutClosed). The body only: joint_Root above the hips
  // stays put in the input, and the repeats carry it on.
  double largest = 0, frame_step = 0;
  for (int f = 0; f < loop->frames; ++f) {
    for (int j = hips; j < c.joints; ++j) {
      largest = std::max(largest, length(c.position(f, j) - a.position(f, j)));
      if (f > 0) frame_step = std::max(frame_step, length(a.position(f, j) - a.position(f - 1, j)));
    }
  }
  EXPECT_LT(largest, (loop->last_repeats_first ? 0.0 : frame_step) + 3.0);
  // Played in a loop it has no seam: the frame after its last (its first, one stride on) is as
  // close to its last as its frames are to each other.
  const int last = loop->frames - 1;
  double seam = 0, step = 0;
  for (int j = hips; j < c.joints; ++j) {  // The body (joint_Root above the hips stays put).
    seam = std::max(seam, length(c.position(0, j) + loop->travel - c.position(last, j)));
    step = std::max(step, length(c.position(last, j) - c.position(last - 1, j)));
  }
  EXPECT_LT(seam, 1.5 * step + 0.5);
}

// A cycle whose last frame is less than half a frame's move short of its first pose (Xbot's walk):
// that frame is the first pose again, not a frame of its own, or every repeat would stand
// still for most of a frame at the seam.
TEST(Loop, ALastFrameNearerTheFirstPoseThanHalfAFramesMoveRepeatsIt) {
  Clip cycle = walk_cycle();
  const int last = cycle.frames - 1;
  // The last frame the first pose again, where the walk's last frame stands (its positions),
  // then two fifths of the way back to the frame before (Xbot's is a fifth, in a walk of longer frames).
  for (int j = 0; j < cycle.skeleton->joint_count(); ++j) {
    const Skeleton::Joint& joint = cycle.skeleton->joint(j);
    for (size_t c = 0; c < joint.channels.size(); ++c) {
      const int i = joint.first_channel + static_cast<int>(c);
      const double at_seam = joint.channels[c] < Channel::kXrotation ? cycle.frame(last)[i] : cycle.frame(0)[i];
      cycle.frame(last)[i] = 0.6 * at_seam + 0.4 * cycle.frame(last - 1)[i];
    }
  }
  const auto loop = find_loop(cycle);
  ASSERT_TRUE(loop);
  EXPECT_TRUE(loop->last_repeats_first);
  EXPECT_EQ(loop->frames, cycle.frames - 1);
  // Cut a whole frame short, it is a frame of its own (AnOpenCycleIsCutClosed).
  cycle.frames -= 1;
  cycle.values.resize(static_cast<size_t>(cycle.frames) * cycle.stride());
  const auto open = find_loop(cycle);
  ASSERT_TRUE(open);
  EXPECT_FALSE(open->last_repeats_first);
}

// A cycle cut open (its last frame the one before its first, as Xbot's walk is) is cut closed
// from its repeats: the last frame its first pose again, one stride on, so that a player that
// wraps at the last keyframe shows no seam; the frames in between are the cycle's, a frame's
// worth slower.
TEST(Loop, AnOpenCycleIsCutClosed) {
  Clip cycle = walk_cycle();
  cycle.frames -= 1;
  cycle.values.resize(static_cast<size_t>(cycle.frames) * cycle.stride());
  auto loop = find_loop(cycle);
  ASSERT_TRUE(loop);
  ASSERT_FALSE(loop->last_repeats_first);
  const Clip cut = cut_cycle(repeat_loop(cycle, *loop, 4), *loop, 1);
  ASSERT_EQ(cut.frames, cycle.frames);
  const GlobalPoses c = forward_kinematics(cut), a = forward_kinematics(cycle);
  const int hips = cycle.skeleton->find("Hips"), last = cut.frames - 1;
  double seam = 0, largest = 0, step = 0;
  for (int j = hips; j < c.joints; ++j) seam = std::max(seam, length(c.position(0, j) + loop->travel - c.position(last, j)));
  EXPECT_LT(seam, 1e-6);
  for (int f = 0; f < cut.frames; ++f) {
    // Frame f shows the cycle at f * N / (N - 1): within a frame's motion of the input's frame f.
    for (int j = hips; j < c.joints; ++j) {
      largest = std::max(largest, length(c.position(f, j) - a.position(f, j)));
      if (f > 0) step = std::max(step, length(a.position(f, j) - a.position(f - 1, j)));
    }
  }
  EXPECT_LT(largest, step + 0.5);
}

}  // namespace
}  // namespace motionstyle
