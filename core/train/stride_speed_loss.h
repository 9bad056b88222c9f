// How a style paces a stride: the hip's ground speed over its window mean, which the path loss
// leaves free (it holds only the integral). Used on the training steps whose contact timing is
// the style clip's, where the output's strides are that clip's strides.
#pragma once

#include <torch/torch.h>

namespace motionstyle {

// [B, T, 4] hip velocity in cm per frame (x, y, z, yaw rate) -> [B, T] ground speed (x, z).
torch::Tensor ground_speed(const torch::Tensor& hip_cm);

// [B] 1 for the pairs where the content and the style clip both move at 1 cm a frame (0.3 m/s)
// or more on average, else 0: where either stands, the style clip's strides and the content's
// path cannot both be met. Inputs [B, T, 4] in cm per frame; no gradient.
torch::Tensor pairs_that_both_move(const torch::Tensor& style_hip_cm, const torch::Tensor& content_hip_cm);

// Mean squared difference of the output's speed profile (speed over its window mean) and the
// style clip's, over pairs_that_both_move: a standing content has no stride to pace. Gradients
// reach `out_hip_cm` only. All three are [B, T, 4] in cm per frame.
torch::Tensor stride_speed_loss(const torch::Tensor& out_hip_cm, const torch::Tensor& style_hip_cm,
                                const torch::Tensor& content_hip_cm);

}  // namespace motionstyle
