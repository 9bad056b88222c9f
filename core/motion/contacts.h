// Foot contact labels from ankle and toe height and speed.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/motion/body_joints.h"
#include "core/motion/kinematics.h"

namespace motionstyle {

// Chosen on the Bandai-Namco data (docs/contacts.md): a planted joint sits within ~1 cm of the
// clip's floor and moves under ~0.5 cm per frame (15 cm/s); a swinging foot is 5+ cm up or
// moves 60+ cm/s. The thresholds sit between, nearer the planted side.
struct ContactThresholds {
  double height_cm = 3.0;           // Above the clip's floor for that joint.
  double speed_cm_per_s = 30.0;     // Joint speed in the world.
  double floor_percentile = 0.05;   // The floor: this low percentile of the joint's height.
};

// Per frame, {left, right}: 1 when the foot touches the ground, else 0.
using ContactLabels = std::vector<std::array<uint8_t, 2>>;

// A run of frames [begin, end) in which one foot touches.
struct ContactSegment {
  int begin = 0, end = 0;
  int frames() const { return end - begin; }
};

// Contact or air runs of at most this many frames (30 fps) are flicker, not steps: a walker's
// stance lasts ~18 frames and its swing ~12, a sprinter's stance ~5.
constexpr int kBriefRunFrames = 2;

// `labels` with every run of at most `brief` frames that has neighbours on both sides flipped
// to their state: shortest first, leftmost first, the runs recomputed after each flip (so a
// gap of a frame inside a stance closes before a step of a frame next to it is dropped). Runs
// at either end are kept: what lies beyond is not known.
ContactLabels without_brief_runs(const ContactLabels& labels, int brief = kBriefRunFrames);

// `labels` (one per frame `from_frame_time` seconds apart) on `frames` frames `to_frame_time`
// apart: each new frame touches where most of the old frames within half a new frame of it do
// (ties touch), or, from a coarser rate, where the nearest old frame does. A 120 fps capture's
// stance of 17 frames is four of the model's; its flickers of a frame or two are outvoted.
ContactLabels resample_contacts(const ContactLabels& labels, double from_frame_time, double to_frame_time,
                                int frames);

// The runs in which `foot` (0 left, 1 right) touches, over the first `frames` frames of `labels`.
std::vector<ContactSegment> contact_segments(const ContactLabels& labels, int foot, int frames);

// Heights (cm, world y) and speeds (cm per frame) of the four foot joints, frame by frame:
// what contact detection needs, from world poses or from pose features alike.
struct FootJoints {
  enum Joint { kAnkleLeft, kToeLeft, kAnkleRight, kToeRight };
  std::vector<double> height[4];
  std::vector<double> speed[4];

  int frames() const { return static_cast<int>(height[0].size()); }
};

FootJoints foot_joints_from_poses(const GlobalPoses& poses, const BodyJoints& body);

ContactLabels detect_contacts(const FootJoints& feet, double frame_time,
                              const ContactThresholds& thresholds = {});

// A joint's floor as detection takes it: the `percentile` low point of the heights of that
// joint on both feet (`left` and `right`, frame by frame) taken together.
double floor_height(const std::vector<double>& left, const std::vector<double>& right, double percentile);

// A foot touches when its ankle or its toe is both low and slow. Each joint's floor is the
// clip's low percentile of that joint's height over both feet, so rigs with different ankle
// heights and clips on raised floors need no tuning.
ContactLabels detect_contacts(const GlobalPoses& poses, const BodyJoints& body,
                              double frame_time, const ContactThresholds& thresholds = {});

}  // namespace motionstyle
