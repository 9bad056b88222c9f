#include "core/motion/treadmill.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/motion/contacts.h"

namespace motionstyle {
namespace {

// At least this share of the lower foot's frames (per joint: ankles, toes) must lie near the
// floor: a cycle in the air (a jump, a swim) has no belt to read.
constexpr double kMinLowShare = 0.4;
// This share of those frames must move with the belt (within half its speed), else the low feet
// scatter (turning on the spot, shuffling) and there is no one belt.
constexpr double kMinCoherentShare = 0.5;
// The hips' net ground travel must stay under this share of the belt's speed.
constexpr double kMaxHipTravelShare = 0.3;

double median(std::vector<double> values) {
  const size_t middle = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + middle, values.end());
  return values[middle];
}

}  // namespace

std::optional<Vec3> treadmill_belt(const GlobalPoses& poses, const BodyJoints& body, double frame_time) {
  if (poses.frames < 3 || !(frame_time > 0)) return std::nullopt;
  const ContactThresholds thresholds;
  const int joints[2][2] = {{body.ankle_left, body.ankle_right}, {body.toe_left, body.toe_right}};
  std::vector<Vec3> low_velocities;
  for (const auto& pair : joints) {
    std::vector<double> heights[2];
    for (int side = 0; side < 2; ++side) {
      for (int f = 0; f < poses.frames; ++f) heights[side].push_back(poses.position(f, pair[side]).y);
    }
    const double floor = floor_height(heights[0], heights[1], thresholds.floor_percentile);
    // Per frame the lower foot only: the one standing on the belt. A swing that passes low (an
    // elderly shuffle) moves the other way, and counted with the stance feet it hid the belt.
    for (int f = 1; f < poses.frames; ++f) {
      const int side = heights[0][f] <= heights[1][f] ? 0 : 1;
      if (heights[side][f] - floor >= thresholds.height_cm) continue;
      const Vec3 step = poses.position(f, pair[side]) - poses.position(f - 1, pair[side]);
      low_velocities.push_back(Vec3{step.x, 0, step.z} * (1.0 / frame_time));
    }
  }
  if (low_velocities.size() < kMinLowShare * 2 * (poses.frames - 1)) return std::nullopt;
  std::vector<double> xs, zs;
  for (const Vec3& v : low_velocities) {
    xs.push_back(v.x);
    zs.push_back(v.z);
  }
  const Vec3 belt{median(xs), 0, median(zs)};
  const double speed = length(belt);
  if (speed < kMinBeltSpeed) return std::nullopt;
  const auto coherent = std::count_if(low_velocities.begin(), low_velocities.end(),
                                      [&](const Vec3& v) { return length(v - belt) < 0.5 * speed; });
  if (coherent < kMinCoherentShare * low_velocities.size()) return std::nullopt;
  const Vec3 travel = poses.position(poses.frames - 1, body.hips) - poses.position(0, body.hips);
  const double hip_speed = std::hypot(travel.x, travel.z) / ((poses.frames - 1) * frame_time);
  if (hip_speed > kMaxHipTravelShare * speed) return std::nullopt;
  return belt;
}

void carry_along(GlobalPoses* poses, const Vec3& per_frame) {
  for (int f = 0; f < poses->frames; ++f) {
    for (int j = 0; j < poses->joints; ++j) {
      poses->positions[static_cast<size_t>(f) * poses->joints + j] += per_frame * static_cast<double>(f);
    }
  }
}

std::optional<Vec3> walk_off_treadmill(GlobalPoses* poses, const BodyJoints& body, double frame_time) {
  const auto belt = treadmill_belt(*poses, body, frame_time);
  if (belt) carry_along(poses, -*belt * frame_time);
  return belt;
}

}  // namespace motionstyle
