#include "core/stylize/posture_refinement.h"

#include <algorithm>
#include <cmath>

#include "core/motion/features.h"

namespace motionstyle {
namespace {

// 1 for the feature joints of the legs, 0 for the others: [J].
torch::Tensor leg_mask() {
  const auto& names = feature_joint_names();
  torch::Tensor mask = torch::zeros({static_cast<int64_t>(names.size())});
  for (size_t j = 0; j < names.size(); ++j) {
    if (is_leg_joint(names[j])) mask[static_cast<int64_t>(j)] = 1.0;
  }
  return mask;
}

// Positions [B, T, J, 3] less their mean over the window: the motion about the mean pose.
torch::Tensor centred(const torch::Tensor& positions) { return positions - positions.mean(1, /*keepdim=*/true); }

}  // namespace

torch::Tensor style_pull(const torch::Tensor& content_statistics, const torch::Tensor& style_statistics,
                         const torch::Tensor& units, const RefinementOptions& options) {
  // Range per joint: the spreads (statistic 1) averaged over the axes, floored at 1 cm.
  const auto range = [](const torch::Tensor& s) { return s.select(0, 1).mean(-1).clamp_min(1.0); };
  const torch::Tensor ratio = (range(content_statistics) / range(style_statistics)).log().abs();
  torch::Tensor pull = (-ratio / options.content_ratio_scale).exp();
  // Where a joint stands, on its farthest axis, in units of how far styles move it.
  if (options.content_offset_units > 0) {
    const torch::Tensor offset =
        ((content_statistics.select(0, 0) - style_statistics.select(0, 0)).abs() / units.select(0, 0)).amax(-1);
    pull = pull * (-offset / options.content_offset_units).exp();
  }
  return pull;
}

double same_motion(const torch::Tensor& pull, const RefinementOptions& options) {
  const double mean = pull.mean().item<double>();
  const double span = options.same_motion_pull - options.other_motion_pull;
  if (span <= 0) return mean >= options.same_motion_pull ? 1.0 : 0.0;
  return std::clamp((mean - options.other_motion_pull) / span, 0.0, 1.0);
}

torch::Tensor refine_latents(nn::ManifoldImpl& manifold, const PostureMeasure& measure, const torch::Tensor& units,
                             const torch::Tensor& hip,
                             const torch::Tensor& latent, const torch::Tensor& style, const torch::Tensor& strength,
                             const torch::Tensor& pull, const RefinementOptions& options) {
  if (options.steps <= 0) return latent;
  // The caller runs in inference mode; the fit needs gradients with respect to the latent
  // alone, so the manifold's weights take none (autograd::grad, not backward: no .grad is
  // written, and worker threads sharing the manifold do not race).
  c10::InferenceMode no_inference(false);
  torch::AutoGradMode gradients(true);
  const torch::Tensor h = hip.clone(), start = latent.clone(), unit = units.clone().unsqueeze(0);
  const torch::Tensor motion_unit = unit.select(1, 1).unsqueeze(1);  // The spreads' units: [1, 1, J, 3].
  torch::Tensor goal, start_legs;
  const torch::Tensor legs = leg_mask().view({1, 1, -1, 1});
  // The legs' motion is the hip velocity's and the contacts': it is held, and only where the
  // legs stand on average (how far the knees bend, the feet apart) is fitted, if at all.
  const torch::Tensor leg_share = legs.view({1, -1}) * (options.fit_legs ? 1.0 : 0.0);
  const torch::Tensor weight =
      torch::stack({pull * (1 - legs.view({1, -1}) + leg_share), pull * (1 - legs.view({1, -1}))}, 1).unsqueeze(-1);
  torch::Tensor z = latent.clone().requires_grad_(true);
  // Adam by hand: one tensor, no optimiser object per call.
  torch::Tensor m = torch::zeros_like(start), v = torch::zeros_like(start);
  const double beta1 = 0.9, beta2 = 0.999, epsilon = 1e-8;
  for (int step = 1; step <= options.steps; ++step) {
    const torch::Tensor positions = measure.positions_cm(manifold.decode(h, z));
    const torch::Tensor statistics = PostureMeasure::statistics_of_positions(positions);
    if (step == 1) {
      const torch::Tensor from = statistics.detach();
      goal = from + (style - from) * strength.view({-1, 1, 1, 1});
      start_legs = centred(positions.detach());
    }
    torch::Tensor loss = ((statistics - goal).abs() / unit * weight).mean({1, 2, 3}).sum();
    // Frame by frame, the legs stay where the network put them: their steps are the contacts'.
    if (options.leg_hold > 0) {
      loss = loss + options.leg_hold * ((centred(positions) - start_legs).abs() / motion_unit * legs).mean({1, 2, 3}).sum();
    }
    if (options.latent_weight > 0) loss = loss + options.latent_weight * (z - start).pow(2).mean({1, 2}).sum();
    const torch::Tensor grad = torch::autograd::grad({loss}, {z})[0];
    torch::NoGradGuard no_grad;
    m.mul_(beta1).add_(grad, 1 - beta1);
    v.mul_(beta2).addcmul_(grad, grad, 1 - beta2);
    const double correction1 = 1 - std::pow(beta1, step), correction2 = 1 - std::pow(beta2, step);
    // The rate falls linearly to nothing: Adam's steps keep their size near the optimum, and
    // with a constant rate the last ones would wander, so that the float rounding of another
    // thread count (a server's against the client's) gave answers degrees apart.
    const double rate = options.rate * (options.steps - step + 1) / options.steps;
    z.sub_(m / correction1 / ((v / correction2).sqrt() + epsilon) * rate);
  }
  return z.detach();
}

}  // namespace motionstyle
