#include "core/metrics/trajectory_error.h"

#include <algorithm>
#include <cmath>

namespace motionstyle {

TrajectoryError trajectory_error(const RootTrajectory& actual, const RootTrajectory& requested) {
  const int frames = std::min(actual.frames(), requested.frames());
  TrajectoryError e;
  if (frames == 0) return e;
  for (int f = 0; f < frames; ++f) {
    const Vec3 d = actual.positions[f] - requested.positions[f];
    e.xz_cm += std::sqrt(d.x * d.x + d.z * d.z);
    e.angle_rad += std::fabs(wrap_angle(actual.yaw[f] - requested.yaw[f]));
  }
  e.xz_cm /= frames;
  e.angle_rad /= frames;
  return e;
}

double path_length(const RootTrajectory& path) {
  double length = 0;
  for (int f = 1; f < path.frames(); ++f) {
    const Vec3 d = path.positions[f] - path.positions[f - 1];
    length += std::sqrt(d.x * d.x + d.z * d.z);
  }
  return length;
}

double heading_change(const RootTrajectory& path) {
  double turn = 0;
  for (int f = 1; f < path.frames(); ++f) turn += wrap_angle(path.yaw[f] - path.yaw[f - 1]);
  return std::fabs(turn);
}

}  // namespace motionstyle
