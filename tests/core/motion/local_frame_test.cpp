#include "core/motion/local_frame.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace motionstyle {
namespace {

struct Analysed {
  Clip clip;
  GlobalPoses poses;
  BodyJoints body;
  RootTrajectory root;
  HipVelocity h;
};

Analysed analyse(const std::string& name) {
  Analysed a{testing::load_sample(name), {}, {}, {}, {}};
  a.poses = forward_kinematics(a.clip);
  a.body = BodyJoints::Resolve(*a.clip.skeleton).value();
  a.root = compute_root_trajectory(a.poses, a.body, a.clip.frame_time);
  a.h = compute_hip_velocity(a.poses, a.body, a.root);
  return a;
}

TEST(HipVelocity, IntegratesBackToTheHipGroundPathOfATenSecondClip) {
  const Analysed a = analyse("dataset-2_walk_elderly_002");
  ASSERT_GE(a.clip.frames * a.clip.frame_time, 10.0);
  const RootTrajectory path = integrate_hip_velocity(a.h, a.root.positions[0], a.root.yaw[0]);
  double worst = 0;
  for (int f = 0; f < a.clip.frames; ++f) {
    const Vec3 hips = a.poses.position(f, a.body.hips);
    worst = std::max(worst, std::hypot(path.positions[f].x - hips.x, path.positions[f].z - hips.z));
    EXPECT_NEAR(path.yaw[f], a.root.yaw[f], 1e-9);
  }
  EXPECT_LT(worst, 0.5);
}

TEST(HipVelocity, WalkingForwardIsPositiveZInTheLocalFrame) {
  const Analysed a = analyse("dataset-2_walk_normal_001");
  double forward = 0, sideways = 0;
  for (const Vec3& v : a.h.velocity) {
    forward += v.z;
    sideways += v.x;
  }
  forward /= a.h.frames();
  sideways /= a.h.frames();
  EXPECT_GT(forward, 2.0);  // cm per frame: about 1 m/s.
  EXPECT_LT(std::fabs(sideways), 0.3 * forward);
}

TEST(RootTrajectory, TurnsChangeTheFacingTheRightWay) {
  const Analysed left = analyse("dataset-2_walk-turn-left_exhausted_004");
  const Analysed right = analyse("dataset-2_walk-turn-right_feminine_002");
  // Turning left rotates forward (+z) towards left (+x): a positive yaw about +y.
  EXPECT_GT(left.root.yaw.back() - left.root.yaw.front(), 0.8);
  EXPECT_LT(right.root.yaw.back() - right.root.yaw.front(), -0.8);
}

TEST(RootTrajectory, RootIsOnTheGroundUnderTheHips) {
  const Analysed a = analyse("dataset-2_run_active_003");
  for (int f = 0; f < a.clip.frames; ++f) {
    EXPECT_EQ(a.root.positions[f].y, 0.0);
    EXPECT_DOUBLE_EQ(a.root.positions[f].x, a.poses.position(f, a.body.hips).x);
  }
}

TEST(WrapAngle, WrapsIntoHalfOpenRange) {
  EXPECT_NEAR(wrap_angle(3 * 3.14159265358979), 3.14159265358979, 1e-9);
  EXPECT_NEAR(wrap_angle(-0.5), -0.5, 1e-12);
  EXPECT_NEAR(wrap_angle(7.0), 7.0 - 2 * 3.14159265358979323846, 1e-9);
}

}  // namespace
}  // namespace motionstyle
