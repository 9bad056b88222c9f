#include "core/motion/contacts.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/motion/resample.h"
#include "test_support.h"

namespace motionstyle {
namespace {

ContactLabels contacts_of(const Clip& clip) {
  const GlobalPoses poses = forward_kinematics(clip);
  return detect_contacts(poses, BodyJoints::Resolve(*clip.skeleton).value(), clip.frame_time);
}

// The frames where a foot touches down (0 -> 1).
std::vector<int> touch_downs(const ContactLabels& labels, int foot) {
  std::vector<int> out;
  for (size_t f = 1; f < labels.size(); ++f) {
    if (!labels[f - 1][foot] && labels[f][foot]) out.push_back(static_cast<int>(f));
  }
  return out;
}

// One foot's labels from a string: '#' touches, '.' in the air; the other foot in the air.
ContactLabels labels_of(const std::string& left) {
  ContactLabels out(left.size(), {0, 0});
  for (size_t f = 0; f < left.size(); ++f) out[f][0] = left[f] == '#';
  return out;
}

std::string left_of(const ContactLabels& labels) {
  std::string out;
  for (const auto& frame : labels) out += frame[0] ? '#' : '.';
  return out;
}

TEST(Contacts, BriefRunsAreFlickerAndLongerOnesSteps) {
  // A stance broken by a frame, a step of two frames in a swing, and a one-frame gap next to a
  // one-frame step (the gap closes first, so the step joins the stance).
  EXPECT_EQ(left_of(without_brief_runs(labels_of("######.#####.....##......####.#.....######"))),
            "############.............######.....######");
  // Three frames are a step (a sprinter's stance is ~5), and runs at the ends are kept.
  EXPECT_EQ(left_of(without_brief_runs(labels_of("..######...###...######.."))), "..######...###...######..");
  EXPECT_EQ(left_of(without_brief_runs(labels_of("#..######...###"))), "#########...###");
  // The right foot is cleaned on its own.
  ContactLabels both = labels_of("....................");
  for (size_t f = 0; f < both.size(); ++f) both[f][1] = f != 9;
  const ContactLabels cleaned = without_brief_runs(both);
  for (size_t f = 0; f < both.size(); ++f) EXPECT_EQ(cleaned[f][1], 1) << f;
  EXPECT_EQ(left_of(cleaned), "....................");
}

TEST(Contacts, AlternateWithTheGaitOnWalkingClips) {
  for (const char* name : {"dataset-2_walk_normal_001", "dataset-2_walk_elderly_002",
                           "dataset-2_walk_youthful_007", "dataset-2_walk_masculine_003",
                           "dataset-2_run_elderly_004"}) {
    const ContactLabels labels = contacts_of(testing::load_sample(name));
    std::vector<std::pair<int, int>> steps;  // (frame, foot)
    for (int foot = 0; foot < 2; ++foot) {
      for (int f : touch_downs(labels, foot)) steps.emplace_back(f, foot);
    }
    std::sort(steps.begin(), steps.end());
    ASSERT_GE(steps.size(), 4u) << name;
    for (size_t i = 1; i < steps.size(); ++i) {
      EXPECT_NE(steps[i].second, steps[i - 1].second)
          << name << ": two touch-downs of the same foot in a row at frame " << steps[i].first;
    }
  }
}

TEST(Contacts, StandingClipKeepsBothFeetDown) {
  const ContactLabels labels = contacts_of(testing::load_sample("dataset-2_wave-both-hands_feminine_005"));
  int both = 0;
  for (const auto& c : labels) both += c[0] && c[1];
  EXPECT_GT(both, 0.9 * labels.size());
}

TEST(Contacts, RunningHasFlightPhases) {
  const ContactLabels labels = contacts_of(testing::load_sample("dataset-2_run_active_003"));
  int airborne = 0, double_support = 0;
  for (const auto& c : labels) {
    airborne += !c[0] && !c[1];
    double_support += c[0] && c[1];
  }
  EXPECT_GT(airborne, 0.3 * labels.size());
  EXPECT_EQ(double_support, 0);
}

TEST(Contacts, ThresholdsAreRateIndependent) {
  // The same walk resampled to 60 fps touches the ground for the same share of the time.
  const Clip clip = testing::load_sample("dataset-2_walk_normal_001");
  const auto duty = [](const ContactLabels& labels) {
    double down = 0;
    for (const auto& c : labels) down += c[0] + c[1];
    return down / (2.0 * labels.size());
  };
  const double at_30 = duty(contacts_of(clip));
  const double at_60 = duty(contacts_of(resample(clip, 1.0 / 60.0)));
  EXPECT_GT(at_30, 0.4);
  EXPECT_LT(at_30, 0.8);
  EXPECT_NEAR(at_60, at_30, 0.05);
}

TEST(Contacts, ResampledLabelsKeepStancesAndOutvoteFlicker) {
  // 120 fps to 30: each new frame takes the majority of the four old frames about it, ties
  // touching. A stance of 17 frames is five of the model's, a lift of 9 two; a gap of one frame
  // is outvoted.
  const std::string at_120 = "........#################.........########.#####################........";
  EXPECT_EQ(left_of(resample_contacts(labels_of(at_120), 1.0 / 120, 1.0 / 30, 19)), "..#####..########..");
  // The same rate: the labels as they are. A coarser rate (10 fps to 30): the nearest frame.
  EXPECT_EQ(left_of(resample_contacts(labels_of(at_120), 1.0 / 30, 1.0 / 30, 20)), at_120.substr(0, 20));
  EXPECT_EQ(left_of(resample_contacts(labels_of("..##.."), 0.1, 1.0 / 30, 16)), ".....######.....");
  // Past the last old frame, the last one holds; no labels give no contacts.
  EXPECT_EQ(left_of(resample_contacts(labels_of("##"), 1.0 / 30, 1.0 / 30, 4)), "####");
  EXPECT_EQ(left_of(resample_contacts({}, 1.0 / 30, 1.0 / 30, 3)), "...");
}

TEST(Contacts, SegmentsAreTheRunsOfOneFoot) {
  const ContactLabels labels = {{1, 0}, {1, 0}, {0, 1}, {1, 1}, {1, 1}, {0, 0}, {1, 0}};
  const auto left = contact_segments(labels, 0, 7);
  ASSERT_EQ(left.size(), 3u);
  EXPECT_EQ(left[0].begin, 0);
  EXPECT_EQ(left[0].end, 2);
  EXPECT_EQ(left[1].frames(), 2);
  EXPECT_EQ(left[2].begin, 6);
  EXPECT_EQ(left[2].end, 7);
  const auto right = contact_segments(labels, 1, 4);  // Cut at 4 frames.
  ASSERT_EQ(right.size(), 1u);
  EXPECT_EQ(right[0].begin, 2);
  EXPECT_EQ(right[0].end, 4);
  EXPECT_TRUE(contact_segments({}, 0, 10).empty());
}

}  // namespace
}  // namespace motionstyle
