#include "core/motion/local_frame.h"

#include <algorithm>
#include <cmath>

namespace motionstyle {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Gaussian smoothing of 2-D unit directions (x, z), renormalised; edges use the nearest frame.
std::vector<Vec3> smooth_directions(const std::vector<Vec3>& directions, double sigma_frames) {
  const int n = static_cast<int>(directions.size());
  if (sigma_frames <= 0 || n < 2) return directions;
  const int radius = static_cast<int>(std::ceil(3 * sigma_frames));
  std::vector<double> kernel(2 * radius + 1);
  for (int k = -radius; k <= radius; ++k) {
    kernel[k + radius] = std::exp(-0.5 * k * k / (sigma_frames * sigma_frames));
  }
  std::vector<Vec3> out(n);
  for (int t = 0; t < n; ++t) {
    Vec3 sum;
    for (int k = -radius; k <= radius; ++k) {
      const int s = std::clamp(t + k, 0, n - 1);
      sum += directions[s] * kernel[k + radius];
    }
    const double len = std::hypot(sum.x, sum.z);
    out[t] = len > 1e-9 ? Vec3{sum.x / len, 0, sum.z / len} : directions[t];
  }
  return out;
}

}  // namespace

double wrap_angle(double radians) {
  double a = std::fmod(radians + kPi, 2 * kPi);
  if (a <= 0) a += 2 * kPi;
  return a - kPi;
}

RootTrajectory compute_root_trajectory(const GlobalPoses& poses, const BodyJoints& body,
                                       double frame_time) {
  RootTrajectory root;
  root.positions.resize(poses.frames);
  root.yaw.resize(poses.frames);
  std::vector<Vec3> forward(poses.frames);
  const Vec3 up{0, 1, 0};
  for (int f = 0; f < poses.frames; ++f) {
    const Vec3 hips = poses.position(f, body.hips);
    root.positions[f] = {hips.x, 0, hips.z};
    Vec3 left = poses.position(f, body.upper_leg_left) - poses.position(f, body.upper_leg_right);
    left.y = 0;
    const Vec3 ahead = cross(left, up);  // left x up = forward in a right-handed frame.
    const double len = std::hypot(ahead.x, ahead.z);
    forward[f] = len > 1e-9 ? Vec3{ahead.x / len, 0, ahead.z / len}
                            : (f > 0 ? forward[f - 1] : Vec3{0, 0, 1});
  }
  forward = smooth_directions(forward, kFacingSmoothingSeconds / frame_time);
  for (int f = 0; f < poses.frames; ++f) {
    double yaw = std::atan2(forward[f].x, forward[f].z);
    // Keep the yaw continuous so that differences are small angles.
    if (f > 0) yaw = root.yaw[f - 1] + wrap_angle(yaw - root.yaw[f - 1]);
    root.yaw[f] = yaw;
  }
  return root;
}

HipVelocity compute_hip_velocity(const GlobalPoses& poses, const BodyJoints& body,
                                 const RootTrajectory& root) {
  HipVelocity h;
  const int n = poses.frames;
  h.velocity.resize(n);
  h.yaw_rate.resize(n);
  for (int t = 1; t < n; ++t) {
    const Vec3 delta = poses.position(t, body.hips) - poses.position(t - 1, body.hips);
    h.velocity[t] = rotate(conjugate(root.rotation(t)), delta);
    h.yaw_rate[t] = root.yaw[t] - root.yaw[t - 1];
  }
  if (n > 1) {
    h.velocity[0] = h.velocity[1];
    h.yaw_rate[0] = h.yaw_rate[1];
  }
  return h;
}

RootTrajectory integrate_hip_velocity(const HipVelocity& h, const Vec3& start_position,
                                      double start_yaw) {
  RootTrajectory root;
  const int n = h.frames();
  root.positions.resize(n);
  root.yaw.resize(n);
  if (n == 0) return root;
  root.positions[0] = {start_position.x, 0, start_position.z};
  root.yaw[0] = start_yaw;
  for (int t = 1; t < n; ++t) {
    root.yaw[t] = root.yaw[t - 1] + h.yaw_rate[t];
    const Vec3 ground{h.velocity[t].x, 0, h.velocity[t].z};
    root.positions[t] = root.positions[t - 1] + rotate(root.rotation(t), ground);
  }
  return root;
}

}  // namespace motionstyle
