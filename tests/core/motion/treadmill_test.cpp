#include "core/motion/treadmill.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/metrics/contact_metrics.h"
#include "core/motion/analysis.h"
#include "test_support.h"

namespace motionstyle {
namespace {

double mean_hip_speed(const Clip& clip) {
  const GlobalPoses poses = forward_kinematics(clip);
  const int hips = clip.skeleton->find("Hips");
  const Vec3 travel = poses.position(poses.frames - 1, hips) - poses.position(0, hips);
  return std::hypot(travel.x, travel.z) / ((poses.frames - 1) * clip.frame_time);
}

std::optional<Vec3> belt_of(const Clip& clip) {
  return treadmill_belt(forward_kinematics(clip), BodyJoints::Resolve(*clip.skeleton).value(), clip.frame_time);
}

TEST(Treadmill, AWalkWithItsTravelTakenOutStridesOnABeltAtItsSpeed) {
  const Clip walk = testing::load_sample("dataset-2_walk_normal_001");
  const Clip in_place = testing::on_treadmill(walk);
  ASSERT_LT(mean_hip_speed(in_place), 1.0);
  const auto belt = belt_of(in_place);
  ASSERT_TRUE(belt.has_value());
  EXPECT_NEAR(length(*belt), mean_hip_speed(walk), 0.15 * mean_hip_speed(walk));
  // Backward: against the walk's travel.
  const GlobalPoses poses = forward_kinematics(walk);
  const int hips = walk.skeleton->find("Hips");
  const Vec3 travel = poses.position(poses.frames - 1, hips) - poses.position(0, hips);
  EXPECT_LT((belt->x * travel.x + belt->z * travel.z) / (length(*belt) * std::hypot(travel.x, travel.z)), -0.95);

  // Read walked off the belt, its contacts are the walk's.
  const ClipAnalysis walked = analyse_clip(in_place).value(), real = analyse_clip(walk).value();
  EXPECT_GT(length(walked.treadmill_belt), 0.0);
  const ContactChangeCounts counts = count_contact_changes(walked.contacts, real.contacts);
  EXPECT_GE(counts.precision(), 0.9);
  EXPECT_GE(counts.recall(), 0.9);
  // Left on the belt, no foot stands still.
  const GlobalPoses on_belt = forward_kinematics(in_place);
  const ContactLabels sliding = detect_contacts(on_belt, walked.body, in_place.frame_time);
  EXPECT_LT(count_contact_changes(sliding, real.contacts).recall(), 0.5);
}

// A shuffle on the belt (an elderly walk restyled in place): every swing passes 1 cm over the
// floor, moving forward as fast as the stance foot moves back. The belt is the stance foot's.
// (Here the double-support frames keep the stance feet the majority of the low ones, so reading
// every low foot found the belt too; Xbot's walk restyled as elderly, whose low swings were
// two thirds of the low frames, read 101 cm/s with 16% of them on it, and no belt.)
TEST(Treadmill, AShuffleWhoseSwingsPassLowIsReadOnItsBelt) {
  const Clip walk = testing::load_sample("dataset-2_walk_normal_001");
  const Clip in_place = testing::on_treadmill(walk);
  GlobalPoses poses = forward_kinematics(in_place);
  const BodyJoints body = BodyJoints::Resolve(*in_place.skeleton).value();
  const auto reference = treadmill_belt(poses, body, in_place.frame_time);
  ASSERT_TRUE(reference.has_value());
  const auto height = [&](int f, int j) -> double& { return poses.positions[static_cast<size_t>(f) * poses.joints + j].y; };
  double floor = 1e9;
  for (int f = 0; f < poses.frames; ++f) floor = std::min({floor, height(f, body.toe_left), height(f, body.toe_right)});
  for (int f = 0; f < poses.frames; ++f) {
    // The higher foot of the frame comes down to 1 cm over the floor, ankle and toe alike.
    const bool left_higher = height(f, body.ankle_left) > height(f, body.ankle_right);
    const int ankle = left_higher ? body.ankle_left : body.ankle_right, toe = left_higher ? body.toe_left : body.toe_right;
    const double drop = std::min(height(f, ankle), height(f, toe)) - (floor + 1.0);
    if (drop > 0) {
      height(f, ankle) -= drop;
      height(f, toe) -= drop;
    }
  }
  const auto belt = treadmill_belt(poses, body, in_place.frame_time);
  ASSERT_TRUE(belt.has_value());
  EXPECT_NEAR(length(*belt - *reference), 0.0, 0.15 * length(*reference));
}

TEST(Treadmill, CaptureThatTravelsStandsOrTurnsHasNoBelt) {
  for (const std::string& name : testing::sample_names()) {
    SCOPED_TRACE(name);
    const Clip clip = testing::load_sample(name);
    EXPECT_FALSE(belt_of(clip).has_value());
    EXPECT_EQ(length(analyse_clip(clip).value().treadmill_belt), 0.0);
  }
}

TEST(Treadmill, CarriedAlongAndBackIsTheSamePoses) {
  const Clip walk = testing::load_sample("dataset-2_walk_normal_001");
  const GlobalPoses poses = forward_kinematics(walk);
  GlobalPoses moved = poses;
  carry_along(&moved, {1.5, 0, -2});
  EXPECT_NEAR(moved.position(10, 3).x - poses.position(10, 3).x, 15.0, 1e-9);
  EXPECT_NEAR(moved.position(10, 3).z - poses.position(10, 3).z, -20.0, 1e-9);
  carry_along(&moved, {-1.5, 0, 2});
  for (size_t i = 0; i < poses.positions.size(); ++i) EXPECT_NEAR(length(moved.positions[i] - poses.positions[i]), 0.0, 1e-9);
}

}  // namespace
}  // namespace motionstyle
