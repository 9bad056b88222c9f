#include "core/metrics/trajectory_error.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/motion/analysis.h"
#include "test_support.h"

namespace motionstyle {
namespace {

RootTrajectory straight(int frames, double step, double yaw) {
  RootTrajectory r;
  for (int f = 0; f < frames; ++f) {
    r.positions.push_back({0, 0, f * step});
    r.yaw.push_back(yaw);
  }
  return r;
}

TEST(TrajectoryError, KnownOffsetsGiveKnownErrors) {
  const RootTrajectory a = straight(11, 1.0, 0.0);
  // The same path, drifting sideways by 1 cm per frame and turned by 0.1 rad.
  RootTrajectory b = a;
  for (int f = 0; f < b.frames(); ++f) {
    b.positions[f].x += f;
    b.yaw[f] = 0.1;
  }
  const TrajectoryError e = trajectory_error(b, a);
  EXPECT_NEAR(e.xz_cm, 5.0, 1e-12);  // Mean of 0..10.
  EXPECT_NEAR(e.angle_rad, 0.1, 1e-12);
  EXPECT_EQ(trajectory_error(a, a).xz_cm, 0.0);
}

TEST(TrajectoryError, AnglesWrapAroundTheCircle) {
  const TrajectoryError e = trajectory_error(straight(3, 0, 3.1), straight(3, 0, -3.1));
  EXPECT_NEAR(e.angle_rad, 2 * M_PI - 6.2, 1e-9);
}

TEST(TrajectoryError, ARealClipsIntegratedHipVelocityIsItsOwnPath) {
  const ClipAnalysis a = analyse_clip(testing::load_sample("dataset-2_walk-turn-left_exhausted_004")).value();
  const RootTrajectory path = integrate_hip_velocity(a.hip, a.root.positions[0], a.root.yaw[0]);
  const TrajectoryError e = trajectory_error(path, a.root);
  EXPECT_LT(e.xz_cm, 0.5);
  EXPECT_LT(e.angle_rad, 1e-6);
  // Against the path of another clip it is far off.
  const ClipAnalysis other = analyse_clip(testing::load_sample("dataset-2_walk_normal_001")).value();
  EXPECT_GT(trajectory_error(other.root, a.root).xz_cm, 50.0);
}

TEST(TrajectoryError, PathLengthAndHeadingChange) {
  EXPECT_NEAR(path_length(straight(11, 2.0, 0.0)), 20.0, 1e-12);
  // A U-turn through the wrap at pi, with a gait's sway on the way: pi net.
  RootTrajectory turn = straight(41, 0.0, 0.0);
  for (int f = 0; f < turn.frames(); ++f) turn.yaw[f] = wrap_angle(M_PI * f / 40.0 + 0.1 * std::sin(f * 1.3) * (f < 40));
  EXPECT_NEAR(heading_change(turn), M_PI, 1e-9);
  EXPECT_EQ(heading_change(straight(5, 1.0, 2.0)), 0.0);
}

}  // namespace
}  // namespace motionstyle
