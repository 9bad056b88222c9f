#include "core/motion/rotation.h"

#include <cmath>

namespace motionstyle {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 unit_axis(int axis) {
  return {axis == 0 ? 1.0 : 0.0, axis == 1 ? 1.0 : 0.0, axis == 2 ? 1.0 : 0.0};
}

// The value equal to `angle` modulo 2 pi that is nearest to `reference`.
double unwrap_near(double angle, double reference) {
  return angle + 2.0 * kPi * std::round((reference - angle) / (2.0 * kPi));
}

double squared_distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  double d = 0;
  for (int i = 0; i < 3; ++i) d += (a[i] - b[i]) * (a[i] - b[i]);
  return d;
}

// The angle c of a pure rotation about `axis` given as matrix m.
double angle_about_axis(const Mat3& m, int axis) {
  const int p = (axis + 1) % 3;
  const int q = (axis + 2) % 3;
  return std::atan2(m(q, p), m(p, p));
}

Mat3 transpose(const Mat3& m) {
  Mat3 t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t(i, j) = m(j, i);
  return t;
}

Mat3 axis_matrix(int axis, double angle) {
  return matrix_from_quat(Quat::FromAxisAngle(unit_axis(axis), angle));
}

}  // namespace

std::array<int, 3> rotation_axes(RotationOrder order) {
  switch (order) {
    case RotationOrder::kXYZ: return {0, 1, 2};
    case RotationOrder::kXZY: return {0, 2, 1};
    case RotationOrder::kYXZ: return {1, 0, 2};
    case RotationOrder::kYZX: return {1, 2, 0};
    case RotationOrder::kZXY: return {2, 0, 1};
    case RotationOrder::kZYX: return {2, 1, 0};
  }
  return {0, 1, 2};
}

std::string_view rotation_order_name(RotationOrder order) {
  switch (order) {
    case RotationOrder::kXYZ: return "XYZ";
    case RotationOrder::kXZY: return "XZY";
    case RotationOrder::kYXZ: return "YXZ";
    case RotationOrder::kYZX: return "YZX";
    case RotationOrder::kZXY: return "ZXY";
    case RotationOrder::kZYX: return "ZYX";
  }
  return "XYZ";
}

std::optional<RotationOrder> rotation_order_from_axes(int a0, int a1, int a2) {
  for (RotationOrder order : {RotationOrder::kXYZ, RotationOrder::kXZY, RotationOrder::kYXZ,
                              RotationOrder::kYZX, RotationOrder::kZXY, RotationOrder::kZYX}) {
    const auto axes = rotation_axes(order);
    if (axes[0] == a0 && axes[1] == a1 && axes[2] == a2) return order;
  }
  return std::nullopt;
}

Quat quat_from_matrix(const Mat3& m) {
  // Shepperd's method: pick the largest diagonal term for numerical stability.
  const double trace = m(0, 0) + m(1, 1) + m(2, 2);
  Quat q;
  if (trace > 0) {
    const double s = std::sqrt(trace + 1.0) * 2.0;
    q = {0.25 * s, (m(2, 1) - m(1, 2)) / s, (m(0, 2) - m(2, 0)) / s, (m(1, 0) - m(0, 1)) / s};
  } else if (m(0, 0) > m(1, 1) && m(0, 0) > m(2, 2)) {
    const double s = std::sqrt(1.0 + m(0, 0) - m(1, 1) - m(2, 2)) * 2.0;
    q = {(m(2, 1) - m(1, 2)) / s, 0.25 * s, (m(0, 1) + m(1, 0)) / s, (m(0, 2) + m(2, 0)) / s};
  } else if (m(1, 1) > m(2, 2)) {
    const double s = std::sqrt(1.0 + m(1, 1) - m(0, 0) - m(2, 2)) * 2.0;
    q = {(m(0, 2) - m(2, 0)) / s, (m(0, 1) + m(1, 0)) / s, 0.25 * s, (m(1, 2) + m(2, 1)) / s};
  } else {
    const double s = std::sqrt(1.0 + m(2, 2) - m(0, 0) - m(1, 1)) * 2.0;
    q = {(m(1, 0) - m(0, 1)) / s, (m(0, 2) + m(2, 0)) / s, (m(1, 2) + m(2, 1)) / s, 0.25 * s};
  }
  return normalized(q);
}

Mat3 matrix_from_quat(const Quat& q) {
  const double xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const double xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const double wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  Mat3 m;
  m.m = {1 - 2 * (yy + zz), 2 * (xy - wz),     2 * (xz + wy),
         2 * (xy + wz),     1 - 2 * (xx + zz), 2 * (yz - wx),
         2 * (xz - wy),     2 * (yz + wx),     1 - 2 * (xx + yy)};
  return m;
}

std::array<double, 6> six_d_from_matrix(const Mat3& m) {
  return {m(0, 0), m(1, 0), m(2, 0), m(0, 1), m(1, 1), m(2, 1)};
}

Mat3 matrix_from_six_d(const std::array<double, 6>& six_d) {
  Vec3 a{six_d[0], six_d[1], six_d[2]};
  Vec3 b{six_d[3], six_d[4], six_d[5]};
  double na = length(a);
  if (na < 1e-12) { a = {1, 0, 0}; na = 1; }
  const Vec3 c0 = a * (1.0 / na);
  Vec3 c1 = b - c0 * dot(c0, b);
  double n1 = length(c1);
  if (n1 < 1e-12) {
    // b is parallel to a: any perpendicular will do.
    c1 = std::fabs(c0.x) < 0.9 ? cross(c0, Vec3{1, 0, 0}) : cross(c0, Vec3{0, 1, 0});
    n1 = length(c1);
  }
  c1 = c1 * (1.0 / n1);
  const Vec3 c2 = cross(c0, c1);
  Mat3 m;
  m.m = {c0.x, c1.x, c2.x, c0.y, c1.y, c2.y, c0.z, c1.z, c2.z};
  return m;
}

Quat quat_from_euler(const std::array<double, 3>& angles, RotationOrder order) {
  const auto axes = rotation_axes(order);
  return Quat::FromAxisAngle(unit_axis(axes[0]), angles[0]) *
         Quat::FromAxisAngle(unit_axis(axes[1]), angles[1]) *
         Quat::FromAxisAngle(unit_axis(axes[2]), angles[2]);
}

std::array<double, 3> euler_from_quat(const Quat& q, RotationOrder order,
                                      const std::array<double, 3>& hint) {
  const auto axes = rotation_axes(order);
  const int i = axes[0], j = axes[1], k = axes[2];
  // Even permutations of (x, y, z) flip the signs of the off-diagonal terms used below.
  const double parity = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
  const Mat3 r = matrix_from_quat(q);

  const double sin_b = parity * r(i, k);
  if (std::fabs(sin_b) > 1.0 - 1e-10) {
    // Gimbal lock: only a0 + a2 (or a0 - a2) is determined; keep a0 from the hint.
    const double b = sin_b > 0 ? kPi / 2 : -kPi / 2;
    const double a = hint[0];
    const Mat3 rest = transpose(axis_matrix(j, b)) * transpose(axis_matrix(i, a)) * r;
    return {a, unwrap_near(b, hint[1]), unwrap_near(angle_about_axis(rest, k), hint[2])};
  }
  const double b = std::asin(sin_b);
  const double a = std::atan2(-parity * r(j, k), r(k, k));
  const double c = std::atan2(-parity * r(i, j), r(i, i));

  // The other triple that gives the same rotation: (a + pi, pi - b, c + pi).
  const std::array<double, 3> first{unwrap_near(a, hint[0]), unwrap_near(b, hint[1]),
                                    unwrap_near(c, hint[2])};
  const std::array<double, 3> second{unwrap_near(a + kPi, hint[0]),
                                     unwrap_near(kPi - b, hint[1]),
                                     unwrap_near(c + kPi, hint[2])};
  return squared_distance(first, hint) <= squared_distance(second, hint) ? first : second;
}

Quat slerp(const Quat& a, const Quat& b, double t) {
  Quat end = b;
  double cos_theta = dot(a, b);
  if (cos_theta < 0) {
    end = {-b.w, -b.x, -b.y, -b.z};
    cos_theta = -cos_theta;
  }
  if (cos_theta > 1.0 - 1e-9) {
    return normalized({a.w + (end.w - a.w) * t, a.x + (end.x - a.x) * t,
                       a.y + (end.y - a.y) * t, a.z + (end.z - a.z) * t});
  }
  const double theta = std::acos(cos_theta);
  const double sin_theta = std::sin(theta);
  const double wa = std::sin((1 - t) * theta) / sin_theta;
  const double wb = std::sin(t * theta) / sin_theta;
  return {wa * a.w + wb * end.w, wa * a.x + wb * end.x, wa * a.y + wb * end.y,
          wa * a.z + wb * end.z};
}

Quat rotation_between(const Vec3& from, const Vec3& to) {
  const double lengths = length(from) * length(to);
  if (lengths < 1e-9) return Quat::Identity();
  const Vec3 axis = cross(from, to);
  const double sine = length(axis) / lengths, cosine = dot(from, to) / lengths;
  if (sine < 1e-9) return Quat::Identity();
  return Quat::FromAxisAngle(axis * (1.0 / length(axis)), std::atan2(sine, cosine));
}

}  // namespace motionstyle
