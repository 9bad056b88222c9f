#include "core/stylize/foot_lock.h"

#include <algorithm>
#include <cmath>

#include "core/motion/features.h"

namespace motionstyle {
namespace {

// A segment is pinned only when the decoded ankle sits this close to the clip's floor on
// average (cm): where f_delta says "planted" but the foot is in the air, pinning would drag it.
constexpr double kMaxPlantedAnkleHeight = 6.0;

int slot_of(const char* joint) {
  const auto& names = feature_joint_names();
  return static_cast<int>(std::find(names.begin(), names.end(), joint) - names.begin());
}

}  // namespace

void lock_planted_feet(std::vector<Vec3>* tracked, int frames, const ContactLabels& planted) {
  const int joints = static_cast<int>(feature_joint_names().size());
  const int feet[2][2] = {{slot_of("Foot_L"), slot_of("Toes_L")}, {slot_of("Foot_R"), slot_of("Toes_R")}};
  const auto at = [&](int f, int slot) -> Vec3& { return (*tracked)[static_cast<size_t>(f) * joints + slot]; };
  double floor = 1e300;
  for (int f = 0; f < frames; ++f) floor = std::min({floor, at(f, feet[0][0]).y, at(f, feet[1][0]).y});

  for (int foot = 0; foot < 2; ++foot) {
    for (const ContactSegment& segment : contact_segments(planted, foot, frames)) {
      const int start = segment.begin, end = segment.end - 1;  // Inclusive, as the easing counts.
      double height = 0;
      for (int f = start; f <= end; ++f) height += at(f, feet[foot][0]).y - floor;
      if (height / segment.frames() > kMaxPlantedAnkleHeight) continue;
      for (const int slot : feet[foot]) {
        Vec3 mean;
        for (int f = start; f <= end; ++f) mean += at(f, slot);
        mean = mean * (1.0 / segment.frames());
        // Inside the segment: pinned; the blend frames on either side ease toward it.
        for (int f = std::max(0, start - kFootLockBlendFrames); f <= std::min(frames - 1, end + kFootLockBlendFrames); ++f) {
          const int outside = f < start ? start - f : f > end ? f - end : 0;
          const double weight = 1.0 - static_cast<double>(outside) / (kFootLockBlendFrames + 1);
          Vec3& p = at(f, slot);
          p.x += (mean.x - p.x) * weight;
          p.z += (mean.z - p.z) * weight;
        }
      }
    }
  }
}

Vec3 two_bone_knee(const Vec3& hip, const Vec3& ankle, const Vec3& pole, double thigh, double shin) {
  const Vec3 to_ankle = ankle - hip;
  const double reach = length(to_ankle);
  if (reach < 1e-6) return pole;
  const Vec3 along = to_ankle * (1.0 / reach);
  const double d = std::clamp(reach, std::fabs(thigh - shin) + 1e-6, thigh + shin - 1e-6);
  // The knee's distance along the hip-ankle line, and its distance from that line.
  const double a = (thigh * thigh - shin * shin + d * d) / (2 * d);
  const double r = std::sqrt(std::max(0.0, thigh * thigh - a * a));
  Vec3 bend = (pole - hip) - along * dot(pole - hip, along);
  if (length(bend) < 1e-6) bend = cross(along, Vec3{1, 0, 0});
  if (length(bend) < 1e-6) bend = cross(along, Vec3{0, 0, 1});
  return hip + along * a + bend * (r / length(bend));
}

}  // namespace motionstyle
