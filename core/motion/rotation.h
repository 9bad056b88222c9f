// Conversions between rotation representations: quaternion, matrix, 6D and Euler angles.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "core/motion/math.h"

namespace motionstyle {

// An Euler rotation order, named by the order its channels appear in a BVH file.
// kZXY means R = Rz(a0) * Rx(a1) * Ry(a2): the first channel is the outermost rotation.
enum class RotationOrder { kXYZ, kXZY, kYXZ, kYZX, kZXY, kZYX };

// The three axes (0 = x, 1 = y, 2 = z) of an order, outermost first.
std::array<int, 3> rotation_axes(RotationOrder order);
// "XYZ", "ZXY", ...
std::string_view rotation_order_name(RotationOrder order);
// The order whose axes are (a0, a1, a2); nullopt when they are not a permutation of x, y, z.
std::optional<RotationOrder> rotation_order_from_axes(int a0, int a1, int a2);

Quat quat_from_matrix(const Mat3& m);
Mat3 matrix_from_quat(const Quat& q);

// The continuous 6D representation (Zhou et al. 2019): the matrix's first two columns.
std::array<double, 6> six_d_from_matrix(const Mat3& m);
// Gram-Schmidt back to a rotation; tolerant of unnormalised network output.
Mat3 matrix_from_six_d(const std::array<double, 6>& six_d);

// Euler angles in radians, in channel order.
Quat quat_from_euler(const std::array<double, 3>& angles, RotationOrder order);
// Of the angle triples that give q, the one closest to `hint` (e.g. the previous frame's
// angles), so that animation curves stay continuous and round trips return the same values.
std::array<double, 3> euler_from_quat(const Quat& q, RotationOrder order,
                                      const std::array<double, 3>& hint = {0, 0, 0});

// Spherical linear interpolation along the shortest arc; t in [0, 1].
Quat slerp(const Quat& a, const Quat& b, double t);

// The shortest rotation taking the direction of `from` to that of `to` (none for a zero vector or
// parallel ones; the antiparallel case, which a limb's bend does not give, is left unturned).
Quat rotation_between(const Vec3& from, const Vec3& to);

// The rotation about y by `yaw` radians.
inline Quat yaw_rotation(double yaw) { return Quat::FromAxisAngle({0, 1, 0}, yaw); }

}  // namespace motionstyle
