// The requested path kept under any motion. The transfer network predicts the hip velocity H
// from the trajectory code, and on motions unlike its training data (a backward walk, a punch
// on the spot, another performer's gait) H drifts from the path it was asked for. The
// correction adds to H the slow part of the difference between the requested hip velocity and
// H, so H's integral follows the request while its fast part, the step-by-step rhythm that
// f_delta reads as contact timing, stays H's own.
#pragma once

namespace motionstyle {

// Standard deviation, in model frames (30 fps), of the Gaussian that separates slow from fast:
// its gain is 0.004 at 1 Hz (a stride), 0.25 at 0.5 Hz and 0.7 at 0.25 Hz, so the steps keep
// H's timing and what drifts over a window (2 s) follows the request. Measured on the
// validation pairs (docs/EVALUATION.md): sigma 8 held paths to 0.4 cm but cost a fifth of the
// contact-timing transfer (Ct P 0.63 -> 0.50 for walks timed by other walks); 16 keeps it
// (0.62) at 0.8 cm; 30 lets the path go (1.2 cm, 3.8% on backward walks).
constexpr double kPathCorrectionSigmaFrames = 16.0;

// `hip` and `requested`: `windows` windows of `frames` frames x 4 channels (x, y, z velocity and
// yaw rate, any per-channel scale as long as both share it), contiguous. Adds to `hip`'s
// ground channels (x, z, yaw) the Gaussian-smoothed difference `requested - hip`, each window on
// its own, with the smoothing renormalised at the window's ends. The vertical channel is left
// as predicted: the style may carry the hips lower or higher.
void keep_requested_path(float* hip, const float* requested, int windows, int frames,
                         double sigma_frames = kPathCorrectionSigmaFrames);

}  // namespace motionstyle
