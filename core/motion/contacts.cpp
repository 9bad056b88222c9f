#include "core/motion/contacts.h"

#include <algorithm>

namespace motionstyle {
namespace {

double percentile_height(const GlobalPoses& poses, int joint_a, int joint_b, double p) {
  std::vector<double> heights;
  heights.reserve(2 * poses.frames);
  for (int f = 0; f < poses.frames; ++f) {
    heights.push_back(poses.position(f, joint_a).y);
    heights.push_back(poses.position(f, joint_b).y);
  }
  const size_t k = static_cast<size_t>(p * (heights.size() - 1));
  std::nth_element(heights.begin(), heights.begin() + k, heights.end());
  return heights[k];
}

double speed(const GlobalPoses& poses, int f, int joint, double frame_time) {
  if (poses.frames < 2) return 0;
  const int a = f > 0 ? f - 1 : 0;
  const int b = f > 0 ? f : 1;
  return length(poses.position(b, joint) - poses.position(a, joint)) / frame_time;
}

}  // namespace

ContactLabels detect_contacts(const GlobalPoses& poses, const BodyJoints& body,
                              double frame_time, const ContactThresholds& thresholds) {
  ContactLabels labels(poses.frames, {0, 0});
  if (poses.frames == 0) return labels;
  const double ankle_floor = percentile_height(poses, body.ankle_left, body.ankle_right,
                                               thresholds.floor_percentile);
  const double toe_floor =
      percentile_height(poses, body.toe_left, body.toe_right, thresholds.floor_percentile);
  const auto planted = [&](int f, int joint, double floor) {
    return poses.position(f, joint).y - floor < thresholds.height_cm &&
           speed(poses, f, joint, frame_time) < thresholds.speed_cm_per_s;
  };
  for (int f = 0; f < poses.frames; ++f) {
    labels[f][0] = planted(f, body.ankle_left, ankle_floor) || planted(f, body.toe_left, toe_floor);
    labels[f][1] =
        planted(f, body.ankle_right, ankle_floor) || planted(f, body.toe_right, toe_floor);
  }
  return labels;
}

}  // namespace motionstyle
