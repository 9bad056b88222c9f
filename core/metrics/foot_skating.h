// Foot skating (Zhang et al. 2018, the paper's §5.1): foot speed weighted by how close the foot
// is to the ground, L_f = v_f * clamp(2 - 2^(h/H), 0, 1) with H = 2.5 cm.
#pragma once

#include <vector>

#include "core/motion/contacts.h"
#include "core/motion/kinematics.h"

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

// Segments shorter than this (frames) are not counted by planted_foot_drift: a touch that
// brief is a contact change, not a stance.
constexpr int kMinimumStanceFrames = 5;

// How far planted feet wander, cm: for every stance of at least kMinimumStanceFrames frames in
// `planted`, the farthest the foot's contact point moves on the ground from where it was at the
// stance's first frame, averaged over the stances. The contact point is the ankle or the toe,
// whichever moves less (a walk rolls from heel to toe, so one of the two stays put). Returns
// -1 when there is no such stance.
double planted_foot_drift(const GlobalPoses& poses, const BodyJoints& body, const ContactLabels& planted);

}  // namespace motionstyle
