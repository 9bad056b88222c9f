// Foot skating (Zhang et al. 2018, the paper's §5.1): foot speed weighted by how close the foot
// is to the ground, L_f = v_f * clamp(2 - 2^(h/H), 0, 1) with H = 2.5 cm.
#pragma once

#include <vector>

#include "core/motion/contacts.h"

namespace motionstyle {

constexpr double kFootSkatingHeight = 2.5;  // H, cm.

// One foot joint's track: height above its floor (cm) and speed (cm per frame at 30 fps).
struct FootTrack {
  std::vector<double> height;
  std::vector<double> speed;
};

// The four foot joints' tracks with heights measured from the floor under them: per joint type
// (ankles, toes) the 5th percentile of both feet's heights over the clip or window, so that
// a rig's ankle height or a raised floor does not count as lift.
std::vector<FootTrack> foot_tracks_above_floor(const FootJoints& feet);

// Mean of v * clamp(2 - 2^(h/H), 0, 1) over the frames of all the tracks.
double foot_skating(const std::vector<FootTrack>& tracks, double H = kFootSkatingHeight);

}  // namespace motionstyle
