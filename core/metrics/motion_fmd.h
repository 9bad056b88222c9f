// The samples FMD is computed over (the paper's §5.1): joint velocities, one vector per frame.
#pragma once

#include "core/metrics/frechet.h"

namespace motionstyle {

// Adds the joint velocity part (21 joints x 3, cm per frame in the local frame) of each frame
// of denormalised pose features to `fit`.
void add_joint_velocities(const float* features, int frames, GaussianFit* fit);

// Dimension of those samples.
int joint_velocity_dimension();

}  // namespace motionstyle
