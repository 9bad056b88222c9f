// proj(h) on tensors: the ground path integrated from hip velocity, differentiable, for the
// trajectory loss (Eq. 2) and contact editing (Eq. 6).
#pragma once

#include <torch/torch.h>

namespace motionstyle::nn {

// h's channels are x, y (up), z and the yaw rate: the hip's bounce is y.
constexpr int64_t kVerticalChannel = 1;

// [B, T, 4] hip velocity in cm per frame (x, y, z) and yaw rate -> [B, T, 2] ground path (x, z)
// in cm, starting at the origin facing +z.
torch::Tensor project_hip_path(const torch::Tensor& hip_cm);

}  // namespace motionstyle::nn
