#include "core/metrics/contact_metrics.h"

#include <gtest/gtest.h>

#include "core/motion/kinematics.h"
#include "test_support.h"

namespace motionstyle {
namespace {

ContactLabels from_string(const std::string& left, const std::string& right) {
  ContactLabels labels(left.size());
  for (size_t f = 0; f < left.size(); ++f) labels[f] = {uint8_t(left[f] == '#'), uint8_t(right[f] == '#')};
  return labels;
}

TEST(ContactPrecisionRecall, CountsMatchedChangesWithinTheTolerance) {
  const ContactLabels truth = from_string("####....####", "....####....");
  // Left lifts off 1 frame late (matched), touches down 5 frames late (not matched at 3).
  const ContactLabels predicted = from_string("#####.......", "....####....");
  const ContactChangeCounts c = count_contact_changes(predicted, truth, 3);
  EXPECT_EQ(c.truth, 4);      // left off, left on, right on, right off
  EXPECT_EQ(c.predicted, 3);  // left off, right on, right off
  EXPECT_EQ(c.predicted_matched, 3);
  EXPECT_EQ(c.truth_matched, 3);
  EXPECT_DOUBLE_EQ(c.precision(), 1.0);
  EXPECT_DOUBLE_EQ(c.recall(), 0.75);
}

TEST(ContactPrecisionRecall, KindAndFootMustAgree) {
  const ContactLabels truth = from_string("##..", "....");
  const ContactLabels wrong_foot = from_string("....", "##..");
  const ContactChangeCounts c = count_contact_changes(wrong_foot, truth);
  EXPECT_EQ(c.predicted_matched, 0);
  EXPECT_DOUBLE_EQ(c.precision(), 0.0);
  EXPECT_DOUBLE_EQ(count_contact_changes(truth, truth).recall(), 1.0);
  const ContactLabels still = from_string("####", "####");
  EXPECT_DOUBLE_EQ(count_contact_changes(still, still).precision(), 1.0);  // Nothing due.
}

TEST(ContactPrecisionRecall, RealClipAgainstItselfShiftedByTwoFrames) {
  const Clip clip = testing::load_sample("dataset-2_walk_normal_001");
  const GlobalPoses poses = forward_kinematics(clip);
  const ContactLabels labels = detect_contacts(poses, BodyJoints::Resolve(*clip.skeleton).value(), clip.frame_time);
  ContactLabels shifted(labels.size());
  for (size_t f = 0; f < labels.size(); ++f) shifted[f] = labels[f >= 2 ? f - 2 : 0];
  EXPECT_GT(count_contact_changes(shifted, labels, 3).recall(), 0.9);
  EXPECT_LT(count_contact_changes(shifted, labels, 1).recall(), 0.2);
}

// A clip's own-rate labels are matched within 0.1 s whatever its rate: at 120 fps a
// change 8 frames (67 ms) off is matched, as 2 frames off are at 30 fps.
TEST(ContactPrecisionRecall, TheToleranceIsATimeAtEveryFrameRate) {
  EXPECT_EQ(contact_change_tolerance(1.0 / 30), kContactChangeTolerance);
  EXPECT_EQ(contact_change_tolerance(1.0 / 120), 12);
  EXPECT_EQ(contact_change_tolerance(1.0 / 24), 2);
  EXPECT_EQ(contact_change_tolerance(1.0 / 5), 1);
  const Clip clip = testing::load_sample("dataset-2_walk_normal_001");
  const ContactLabels labels = detect_contacts(forward_kinematics(clip), BodyJoints::Resolve(*clip.skeleton).value(),
                                               clip.frame_time);
  // The same labels at four times the rate, shifted by 8 frames there.
  ContactLabels fast(labels.size() * 4), shifted(labels.size() * 4);
  for (size_t f = 0; f < fast.size(); ++f) {
    fast[f] = labels[f / 4];
    shifted[f] = labels[(f >= 8 ? f - 8 : 0) / 4];
  }
  EXPECT_GT(count_contact_changes(shifted, fast, contact_change_tolerance(1.0 / 120)).recall(), 0.9);
  EXPECT_LT(count_contact_changes(shifted, fast, kContactChangeTolerance).recall(), 0.2);
}

TEST(TouchDowns, CountEachFootComingDownButNotAContactAtTheStart) {
  // Left: planted at the start (not a touch-down), then down again at frame 4. Right: down at 2.
  const ContactLabels labels = from_string("##..##", "..##..");
  EXPECT_EQ(count_touch_downs(labels), 2);
  EXPECT_EQ(count_touch_downs(from_string("####", "####")), 0);
}

TEST(TouchDowns, FlightIsTheShareOfFramesWithBothFeetUp) {
  EXPECT_DOUBLE_EQ(flight_fraction(from_string("#...", "..#.")), 0.5);
  EXPECT_DOUBLE_EQ(flight_fraction(from_string("##", "##")), 0.0);
  EXPECT_DOUBLE_EQ(flight_fraction({}), 0.0);
}

TEST(TouchDowns, ARealRunHasFlightAndAWalkHasNone) {
  const auto labels_of = [](const char* name) {
    const Clip clip = testing::load_sample(name);
    return detect_contacts(forward_kinematics(clip), BodyJoints::Resolve(*clip.skeleton).value(), clip.frame_time);
  };
  const ContactLabels walk = labels_of("dataset-2_walk_normal_001");
  // Heel strike and toe-off blur the labels: a walk shows a few frames with both feet up.
  EXPECT_LT(flight_fraction(walk), kRunFlightFraction);
  EXPECT_GT(count_touch_downs(walk), 4);
  const ContactLabels run = labels_of("dataset-2_run_active_003");
  EXPECT_GT(flight_fraction(run), 0.3);
  EXPECT_GT(flight_fraction(labels_of("dataset-2_run_elderly_004")), kRunFlightFraction);
  EXPECT_GT(count_touch_downs(run), 4);
}

}  // namespace
}  // namespace motionstyle
