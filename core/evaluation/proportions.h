// Clips of other body proportions, made from real capture: the same joint rotations on a rig
// scaled as a whole, or with longer or shorter arms and legs. motionstyle-eval measures the
// style experiment on them, since users' rigs are rarely the capture's.
#pragma once

#include "core/motion/clip.h"

namespace motionstyle {

// `clip` with every bone and the root's positions scaled by `body_scale`, and then the arm and
// leg bones (upper arm to hand, thigh to toes) scaled by `limb_scale`. The root is raised (or
// lowered) by the change in straight-leg hip height, so that the feet stay on the floor. The
// model's joint names are expected (Bandai-Namco dataset 2); others are left as they are.
Clip with_proportions(const Clip& clip, double body_scale, double limb_scale);

}  // namespace motionstyle
