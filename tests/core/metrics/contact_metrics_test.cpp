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

}  // namespace
}  // namespace motionstyle
