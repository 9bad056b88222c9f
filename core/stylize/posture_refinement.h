// Example-based refinement of a transfer: each window's manifold latent is moved so that the
// decoded posture (per joint, the mean and spread of its local position, PostureMeasure) comes
// nearer the style clip's, the hip velocity held. The transfer network reaches the styles it was
// trained on; a style clip of a style it never saw barely moves it (its outputs range half as
// far as real clips). Fitting the posture to the clip itself lets any clip act as a style, as
// the method promises. Joints whose range differs between content and style clip by much (a
// waving arm against a walk's) are the content's doing, not the style's, and are pulled less.
#pragma once

#include <torch/torch.h>

#include "core/nn/manifold.h"
#include "core/stylize/refinement_options.h"
#include "core/train/posture_loss.h"

namespace motionstyle {

// Per joint [J], the pull of the style clip given both clips' statistics ([2, J, 3] each, from
// PostureMeasure, averaged over windows): 1 where their ranges agree.
torch::Tensor style_pull(const torch::Tensor& content_statistics, const torch::Tensor& style_statistics,
                         const torch::Tensor& units, const RefinementOptions& options);

// How far the fit goes, 0 to 1, by how alike the two clips move (the joints' mean pull from
// style_pull): a clip of another motion (a wave as the style of a walk) is the network's to
// read; fitted toward, its own pose leaks into the content's (the posture judge's SA on such
// pairs fell from 0.93 to 0.80).
double same_motion(const torch::Tensor& pull, const RefinementOptions& options);

// latent [N, K, L] for hip [N, T, 4], moved toward the posture statistics `style` ([N, 2, J, 3]):
// each window's goal is its decoded statistics moved `strength` ([N], 0 to 1) of the way to the
// style's, with per-joint weights `pull` ([N, J]), each statistic's difference in `units` ([2, J,
// 3], cm: how much it varies between styles). Returns the refined latents.
torch::Tensor refine_latents(nn::ManifoldImpl& manifold, const PostureMeasure& measure, const torch::Tensor& units,
                             const torch::Tensor& hip,
                             const torch::Tensor& latent, const torch::Tensor& style, const torch::Tensor& strength,
                             const torch::Tensor& pull, const RefinementOptions& options);

}  // namespace motionstyle
