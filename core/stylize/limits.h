// The bounds of every engine option, in one place: the engine checks them, and the HTTP layer
// and the client name them in their messages and in openapi.yaml, so the three never disagree.
#pragma once

namespace motionstyle::limits {

constexpr double kMinSpeedScale = 0.05;  // speed_scale in [kMinSpeedScale, kMaxSpeedScale].
constexpr double kMaxSpeedScale = 4.0;
constexpr int kMaxEditIterations = 2000;  // Contact editing's optimiser steps, in [0, this].
constexpr double kMaxEditWeight = 1e4;    // Contact editing's lambda and sigma, in [0, this].
constexpr int kMaxInterpolationSteps = 64;
constexpr int kMaxBatchWindows = 256;     // Windows in one forward pass.
// A content of more windows (about 50 s at 30 fps) is not fitted toward its style clip
// (posture_refinement.h): 120 steps cost about 0.3 s per window on one core, and a 10 min clip's
// fit would outlast a request's time limit.
constexpr int kMostRefinedWindows = 40;

}  // namespace motionstyle::limits
