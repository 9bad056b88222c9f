#include "core/nn/manifold.h"

#include "core/nn/inference_transformer.h"

namespace motionstyle::nn {

ManifoldImpl::ManifoldImpl(const ManifoldOptions& o) : options_(o) {
  encoder_input_ = register_module(
      "encoder_input", torch::nn::Linear(o.feature_dim + o.hip_channels, o.model_dim));
  encoder_ = register_module(
      "encoder", transformer_encoder(o.model_dim, o.heads, o.feedforward, o.dropout, o.encoder_layers));
  to_mean_ = register_module("to_mean", torch::nn::Linear(o.model_dim, o.latent_dim));
  to_log_var_ = register_module("to_log_var", torch::nn::Linear(o.model_dim, o.latent_dim));
  hip_embedding_ = register_module("hip_embedding", torch::nn::Linear(o.hip_channels, o.model_dim));
  latent_embedding_ =
      register_module("latent_embedding", torch::nn::Linear(o.latent_dim, o.model_dim));
  latent_positions_ = register_parameter(
      "latent_positions", torch::randn({o.latent_tokens, 1, o.model_dim}) * 0.02);
  decoder_ = register_module(
      "decoder", transformer_decoder(o.model_dim, o.heads, o.feedforward, o.dropout, o.decoder_layers));
  output_ = register_module("output", torch::nn::Linear(o.model_dim, o.feature_dim));
  positions_ = register_module("positions", PositionalEncoding(o.model_dim, o.max_frames));
}

LatentDistribution ManifoldImpl::encode(const torch::Tensor& features, const torch::Tensor& hip) {
  // [B, T, F + 4] -> [T, B, D]
  torch::Tensor x = encoder_input_(torch::cat({features, hip}, 2)).transpose(0, 1);
  x = is_training() ? encoder_(positions_(x)) : run_encoder(encoder_, positions_(x));
  // Pool time into K tokens: [T, B, D] -> [B, D, T] -> [B, D, K] -> [B, K, D]
  const torch::Tensor tokens =
      torch::adaptive_avg_pool1d(x.permute({1, 2, 0}), options_.latent_tokens).transpose(1, 2);
  return {to_mean_(tokens), to_log_var_(tokens).clamp(-10, 10)};
}

torch::Tensor ManifoldImpl::decode(const torch::Tensor& hip, const torch::Tensor& latent) {
  const torch::Tensor queries = positions_(hip_embedding_(hip).transpose(0, 1));         // [T, B, D]
  const torch::Tensor memory = latent_embedding_(latent).transpose(0, 1) + latent_positions_;  // [K, B, D]
  const torch::Tensor decoded = is_training() ? decoder_(queries, memory) : run_decoder(decoder_, queries, memory);
  return output_(decoded).transpose(0, 1);
}

torch::Tensor kl_divergence(const LatentDistribution& p) {
  return (-0.5 * (1 + p.log_var - p.mean.pow(2) - p.log_var.exp())).sum({1, 2}).mean();
}

}  // namespace motionstyle::nn
