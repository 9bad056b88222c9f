#include "core/motion/contacts.h"

#include <algorithm>
#include <cmath>

namespace motionstyle {
namespace {

// The interior runs of exactly `length` frames flipped, leftmost first, until none is left.
void flip_runs_of(ContactLabels* labels, int foot, int length) {
  const int frames = static_cast<int>(labels->size());
  bool flipped = true;
  while (flipped) {
    flipped = false;
    for (int begin = 0; begin < frames && !flipped;) {
      int end = begin;
      while (end < frames && (*labels)[end][foot] == (*labels)[begin][foot]) ++end;
      if (begin > 0 && end < frames && end - begin == length) {
        for (int f = begin; f < end; ++f) (*labels)[f][foot] = !(*labels)[f][foot];
        flipped = true;
      }
      begin = end;
    }
  }
}

}  // namespace

double floor_height(const std::vector<double>& left, const std::vector<double>& right, double percentile) {
  std::vector<double> heights(left);
  heights.insert(heights.end(), right.begin(), right.end());
  if (heights.empty()) return 0;
  const size_t k = static_cast<size_t>(percentile * (heights.size() - 1));
  std::nth_element(heights.begin(), heights.begin() + k, heights.end());
  return heights[k];
}

ContactLabels without_brief_runs(const ContactLabels& labels, int brief) {
  ContactLabels out = labels;
  for (int foot = 0; foot < 2; ++foot) {
    for (int length = 1; length <= brief; ++length) flip_runs_of(&out, foot, length);
  }
  return out;
}

FootJoints foot_joints_from_poses(const GlobalPoses& poses, const BodyJoints& body) {
  const int joints[4] = {body.ankle_left, body.toe_left, body.ankle_right, body.toe_right};
  FootJoints feet;
  for (int k = 0; k < 4; ++k) {
    feet.height[k].resize(poses.frames);
    feet.speed[k].resize(poses.frames);
    for (int f = 0; f < poses.frames; ++f) {
      feet.height[k][f] = poses.position(f, joints[k]).y;
      // Frame 0 takes frame 1's speed, as the velocity features do.
      const int a = f > 0 ? f - 1 : 0;
      const int b = f > 0 ? f : std::min(1, poses.frames - 1);
      feet.speed[k][f] = length(poses.position(b, joints[k]) - poses.position(a, joints[k]));
    }
  }
  return feet;
}

ContactLabels detect_contacts(const FootJoints& feet, double frame_time,
                              const ContactThresholds& thresholds) {
  const int frames = feet.frames();
  ContactLabels labels(frames, {0, 0});
  if (frames == 0) return labels;
  const double ankle_floor = floor_height(feet.height[FootJoints::kAnkleLeft],
                                          feet.height[FootJoints::kAnkleRight], thresholds.floor_percentile);
  const double toe_floor = floor_height(feet.height[FootJoints::kToeLeft],
                                        feet.height[FootJoints::kToeRight], thresholds.floor_percentile);
  const double max_speed = thresholds.speed_cm_per_s * frame_time;  // cm per frame
  const auto planted = [&](int joint, int f, double floor) {
    return feet.height[joint][f] - floor < thresholds.height_cm && feet.speed[joint][f] < max_speed;
  };
  for (int f = 0; f < frames; ++f) {
    labels[f][0] = planted(FootJoints::kAnkleLeft, f, ankle_floor) || planted(FootJoints::kToeLeft, f, toe_floor);
    labels[f][1] = planted(FootJoints::kAnkleRight, f, ankle_floor) || planted(FootJoints::kToeRight, f, toe_floor);
  }
  return labels;
}

ContactLabels detect_contacts(const GlobalPoses& poses, const BodyJoints& body,
                              double frame_time, const ContactThresholds& thresholds) {
  return detect_contacts(foot_joints_from_poses(poses, body), frame_time, thresholds);
}

ContactLabels resample_contacts(const ContactLabels& labels, double from_frame_time, double to_frame_time,
                                int frames) {
  ContactLabels out(static_cast<size_t>(std::max(0, frames)), {0, 0});
  const int last = static_cast<int>(labels.size()) - 1;
  if (last < 0) return out;
  const double ratio = to_frame_time / from_frame_time;  // Old frames per new frame.
  for (int f = 0; f < frames; ++f) {
    // The old frames [begin, end) that vote for new frame f.
    const double centre = f * ratio;
    int begin = std::clamp(static_cast<int>(std::lround(centre)), 0, last);
    int end = begin + 1;
    if (ratio > 1) {
      begin = std::clamp(static_cast<int>(std::ceil(centre - ratio / 2 - 1e-9)), 0, last);
      end = std::clamp(static_cast<int>(std::ceil(centre + ratio / 2 - 1e-9)), begin + 1, last + 1);
    }
    for (int foot = 0; foot < 2; ++foot) {
      int down = 0;
      for (int g = begin; g < end; ++g) down += labels[g][foot];
      out[f][foot] = 2 * down >= end - begin;
    }
  }
  return out;
}

std::vector<ContactSegment> contact_segments(const ContactLabels& labels, int foot, int frames) {
  frames = std::min(frames, static_cast<int>(labels.size()));
  std::vector<ContactSegment> out;
  for (int f = 0; f < frames; ++f) {
    if (!labels[f][foot]) continue;
    ContactSegment segment{f, f};
    while (segment.end < frames && labels[segment.end][foot]) ++segment.end;
    out.push_back(segment);
    f = segment.end;
  }
  return out;
}

}  // namespace motionstyle
