// The slow part of a signal over time: what drifts over a window, without the step-by-step
// rhythm. The training-side twin of the path correction's split (core/stylize/path_correction.h),
// differentiable, for losses that must hold a path and leave a stride alone.
#pragma once

#include <torch/torch.h>

namespace motionstyle {

// [B, T, C] -> [B, T, C]: each channel smoothed over time by a Gaussian of standard deviation
// `sigma_frames` (cut at 3 sigma), renormalised at the window's ends so a constant stays
// constant there.
torch::Tensor slow_part(const torch::Tensor& signal, double sigma_frames);

}  // namespace motionstyle
