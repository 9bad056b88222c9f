#include "core/nn/transfer_net.h"

#include "core/nn/inference_transformer.h"

namespace motionstyle::nn {
namespace {

// Two stride-2 convolutions: [B, in, T] -> [B, out, T/4].
torch::nn::Sequential downsampler(int64_t in, int64_t out) {
  using torch::nn::Conv1dOptions;
  return torch::nn::Sequential(
      torch::nn::Conv1d(Conv1dOptions(in, out, 5).stride(2).padding(2).padding_mode(torch::kReplicate)),
      torch::nn::LeakyReLU(torch::nn::LeakyReLUOptions().negative_slope(0.2)),
      torch::nn::Conv1d(Conv1dOptions(out, out, 5).stride(2).padding(2).padding_mode(torch::kReplicate)),
      torch::nn::LeakyReLU(torch::nn::LeakyReLUOptions().negative_slope(0.2)));
}

}  // namespace

TransferNetImpl::TransferNetImpl(const TransferNetOptions& o) : options_(o) {
  using torch::nn::Conv1dOptions;
  style_convs_ = register_module("style_convs", downsampler(o.feature_dim, o.model_dim));
  style_out_ = register_module("style_out", torch::nn::Linear(2 * o.model_dim, o.style_dim));
  style_to_adain_ = register_module("style_to_adain", torch::nn::Linear(o.style_dim, 4 * o.model_dim));
  timing_convs_ = register_module("timing_convs", downsampler(2 + o.hip_channels, o.code_channels));
  trajectory_convs_ = register_module("trajectory_convs", downsampler(o.hip_channels, o.code_channels));
  fuse1_ = register_module("fuse1", torch::nn::Conv1d(Conv1dOptions(2 * o.code_channels, o.model_dim, 3).padding(1)));
  fuse2_ = register_module("fuse2", torch::nn::Conv1d(Conv1dOptions(o.model_dim, o.model_dim, 3).padding(1)));
  transformer_ = register_module(
      "transformer", transformer_encoder(o.model_dim, o.heads, o.feedforward, o.dropout, o.layers));
  positions_ = register_module("positions", PositionalEncoding(o.model_dim, o.max_frames));
  hip_head_ = register_module("hip_head", torch::nn::Linear(o.model_dim, o.hip_channels));
  latent_head_ = register_module("latent_head", torch::nn::Linear(o.model_dim, o.latent_dim));
  if (o.style_to_output) {
    // Zero at first, so a model fine-tuned from one without these starts where that one was.
    style_to_output_ = register_module("style_to_output", torch::nn::Linear(o.style_dim, 2 * o.model_dim));
    style_to_latent_ = register_module("style_to_latent", torch::nn::Linear(o.style_dim, o.latent_tokens * o.latent_dim));
    torch::NoGradGuard no_grad;
    for (auto& p : style_to_output_->parameters()) p.zero_();
    for (auto& p : style_to_latent_->parameters()) p.zero_();
  }
}

torch::Tensor TransferNetImpl::encode_style(const torch::Tensor& features) {
  const torch::Tensor x = style_convs_->forward(features.transpose(1, 2));  // [B, D, T/4]
  // Mean and spread over time: the style is a statistic of the motion, not a timeline.
  return style_out_(torch::cat({x.mean(2), x.std(2, /*unbiased=*/false)}, 1));
}

torch::Tensor TransferNetImpl::encode_contact_timing(const torch::Tensor& contact_probability,
                                                     const torch::Tensor& hip) {
  const torch::Tensor rms = hip.pow(2).mean({1, 2}, /*keepdim=*/true).sqrt() + 1e-3;
  return timing_convs_->forward(torch::cat({contact_probability, hip / rms}, 2).transpose(1, 2));
}

torch::Tensor TransferNetImpl::encode_trajectory(const torch::Tensor& hip) {
  torch::Tensor x = hip.transpose(1, 2);  // [B, 4, T]
  const int64_t k = options_.trajectory_smoothing | 1;  // Odd, so the length is kept.
  if (options_.trajectory_smoothing > 1) {
    x = torch::avg_pool1d(x, {k}, {1}, {k / 2}, /*ceil_mode=*/false, /*count_include_pad=*/false);
  }
  return trajectory_convs_->forward(x);
}

TransferOutput TransferNetImpl::decode(const TransferCodes& codes, int64_t frames) {
  const int64_t d = options_.model_dim;
  const torch::Tensor adain = style_to_adain_(codes.style);  // [B, 4D]: two scale/shift pairs
  torch::Tensor x = torch::leaky_relu(fuse1_(torch::cat({codes.contact_timing, codes.trajectory}, 1)), 0.2);
  x = adaptive_instance_norm(x, adain.slice(1, 0, d), adain.slice(1, d, 2 * d));
  x = torch::leaky_relu(fuse2_(x), 0.2);
  x = adaptive_instance_norm(x, adain.slice(1, 2 * d, 3 * d), adain.slice(1, 3 * d, 4 * d));
  x = torch::nn::functional::interpolate(
      x, torch::nn::functional::InterpolateFuncOptions().size(std::vector<int64_t>{frames})
             .mode(torch::kLinear).align_corners(false));                 // [B, D, T]
  x = positions_(x.permute({2, 0, 1}));                                    // [T, B, D]
  x = is_training() ? transformer_(x) : run_encoder(transformer_, x);
  if (options_.style_to_output) {
    const torch::Tensor film = style_to_output_(codes.style).unsqueeze(0);  // [1, B, 2D]
    x = x * (1 + film.slice(2, 0, d)) + film.slice(2, d, 2 * d);
  }
  TransferOutput out;
  out.hip = hip_head_(x).transpose(0, 1);                                  // [B, T, 4]
  const torch::Tensor tokens =
      torch::adaptive_avg_pool1d(x.permute({1, 2, 0}), options_.latent_tokens).transpose(1, 2);
  out.latent = latent_head_(tokens);                                       // [B, K, L]
  if (options_.style_to_output) {
    out.latent = out.latent + style_to_latent_(codes.style).view({-1, options_.latent_tokens, options_.latent_dim});
  }
  return out;
}

TransferCodes mix_codes(const TransferCodes& from, const TransferCodes& to, double style,
                        double contact_timing, double trajectory) {
  return {torch::lerp(from.style, to.style, style),
          torch::lerp(from.contact_timing, to.contact_timing, contact_timing),
          torch::lerp(from.trajectory, to.trajectory, trajectory)};
}

}  // namespace motionstyle::nn
