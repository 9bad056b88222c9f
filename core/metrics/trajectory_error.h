// How far a motion's ground path is from the one asked for (the paper's XZ and Angle columns).
#pragma once

#include "core/motion/local_frame.h"

namespace motionstyle {

struct TrajectoryError {
  double xz_cm = 0;      // Mean ground distance between the roots, cm.
  double angle_rad = 0;  // Mean absolute facing difference, radians.
};

// Over the frames both have; both paths should start from the same place (integrate the
// requested hip velocity from the output's first root to compare like with like).
TrajectoryError trajectory_error(const RootTrajectory& actual, const RootTrajectory& requested);

// Ground distance the root covers, cm (the sum of its frame-to-frame steps).
double path_length(const RootTrajectory& path);

// How far the facing turns from the first frame to the last, radians, unwrapped (a U-turn is
// pi, two full circles 4 pi); the frame-to-frame sway of a gait cancels out.
double heading_change(const RootTrajectory& path);

}  // namespace motionstyle
