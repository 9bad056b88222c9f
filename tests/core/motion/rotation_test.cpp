#include "core/motion/rotation.h"

#include <gtest/gtest.h>

#include <random>

namespace motionstyle {
namespace {

constexpr double kPi = 3.14159265358979323846;
const RotationOrder kAllOrders[] = {RotationOrder::kXYZ, RotationOrder::kXZY, RotationOrder::kYXZ,
                                    RotationOrder::kYZX, RotationOrder::kZXY, RotationOrder::kZYX};

Quat random_quat(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return normalized({n(rng), n(rng), n(rng), n(rng)});
}

TEST(Rotation, EulerRoundTripsInEveryOrder) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> middle(-1.5, 1.5);
  for (RotationOrder order : kAllOrders) {
    for (int i = 0; i < 200; ++i) {
      const std::array<double, 3> angles{angle(rng), middle(rng), angle(rng)};
      const Quat q = quat_from_euler(angles, order);
      const auto back = euler_from_quat(q, order, angles);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[k], angles[k], 1e-9) << rotation_order_name(order);
    }
  }
}

TEST(Rotation, EulerOrderMatchesAxisProduct) {
  // ZXY means Rz * Rx * Ry: check against explicit axis rotations.
  const std::array<double, 3> angles{0.3, -0.7, 1.1};
  const Quat expected = Quat::FromAxisAngle({0, 0, 1}, 0.3) * Quat::FromAxisAngle({1, 0, 0}, -0.7) *
                        Quat::FromAxisAngle({0, 1, 0}, 1.1);
  EXPECT_LT(angle_between(quat_from_euler(angles, RotationOrder::kZXY), expected), 1e-12);
}

TEST(Rotation, EulerFollowsHintAcrossWrap) {
  // 190 degrees about z written as -170 by a naive extraction; the hint keeps 190.
  const double a = 190.0 * kPi / 180.0;
  const Quat q = quat_from_euler({a, 0.2, 0.1}, RotationOrder::kZXY);
  const auto back = euler_from_quat(q, RotationOrder::kZXY, {3.2, 0.2, 0.1});
  EXPECT_NEAR(back[0], a, 1e-9);
}

TEST(Rotation, EulerSurvivesGimbalLock) {
  for (RotationOrder order : kAllOrders) {
    const Quat q = quat_from_euler({0.4, kPi / 2, -0.3}, order);
    const auto back = euler_from_quat(q, order, {0.4, kPi / 2, 0});
    EXPECT_LT(angle_between(quat_from_euler(back, order), q), 1e-6) << rotation_order_name(order);
  }
}

TEST(Rotation, MatrixAndQuaternionAgree) {
  std::mt19937 rng(3);
  for (int i = 0; i < 200; ++i) {
    const Quat q = random_quat(rng);
    const Vec3 v{1.5, -2.0, 0.25};
    const Vec3 a = rotate(q, v);
    const Vec3 b = matrix_from_quat(q) * v;
    EXPECT_NEAR(length(a - b), 0.0, 1e-12);
    EXPECT_LT(angle_between(quat_from_matrix(matrix_from_quat(q)), q), 1e-7);
  }
}

TEST(Rotation, SixDRoundTripsAndOrthonormalisesNoise) {
  std::mt19937 rng(5);
  for (int i = 0; i < 100; ++i) {
    const Quat q = random_quat(rng);
    auto six_d = six_d_from_matrix(matrix_from_quat(q));
    EXPECT_LT(angle_between(quat_from_matrix(matrix_from_six_d(six_d)), q), 1e-7);
    for (double& v : six_d) v *= 3.0;  // Unnormalised network output.
    const Mat3 m = matrix_from_six_d(six_d);
    EXPECT_NEAR(length(m.column(0)), 1.0, 1e-12);
    EXPECT_NEAR(dot(m.column(0), m.column(1)), 0.0, 1e-12);
    EXPECT_LT(angle_between(quat_from_matrix(m), q), 1e-7);
  }
}

TEST(Rotation, SlerpIsConstantSpeedAndShortestPath) {
  const Quat a = Quat::Identity();
  const Quat b = Quat::FromAxisAngle({0, 1, 0}, 1.2);
  for (double t : {0.0, 0.25, 0.5, 1.0}) {
    EXPECT_NEAR(angle_between(slerp(a, b, t), a), 1.2 * t, 1e-9);
  }
  const Quat negated{-b.w, -b.x, -b.y, -b.z};  // Same rotation, other hemisphere.
  EXPECT_NEAR(angle_between(slerp(a, negated, 0.5), a), 0.6, 1e-9);
}

}  // namespace
}  // namespace motionstyle
