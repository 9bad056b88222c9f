// The motion manifold (the paper's Fig. 4): a conditional VAE whose encoder reads a whole
// window into a few sequence-level latent tokens, and whose transformer decoder takes the
// embedded hip velocity (with positional encoding) as its queries and attends to the latent.
#pragma once

#include <torch/torch.h>

#include "core/nn/layers.h"

namespace motionstyle::nn {

struct ManifoldOptions {
  int64_t feature_dim = 252;  // Normalised pose features per frame.
  int64_t hip_channels = 4;
  int64_t model_dim = 128;
  int64_t heads = 4;
  int64_t encoder_layers = 2;
  int64_t decoder_layers = 3;
  int64_t feedforward = 256;
  int64_t latent_tokens = 4;   // The window's latent: this many tokens, each pooled over time.
  int64_t latent_dim = 32;
  int64_t max_frames = 240;
  double dropout = 0.1;
};

struct LatentDistribution {
  torch::Tensor mean;     // [B, latent_tokens, latent_dim]
  torch::Tensor log_var;  // Same shape.
};

class ManifoldImpl : public torch::nn::Module {
 public:
  explicit ManifoldImpl(const ManifoldOptions& options = {});

  // features [B, T, F], hip [B, T, 4] -> the posterior over the latent.
  LatentDistribution encode(const torch::Tensor& features, const torch::Tensor& hip);
  // hip [B, T, 4], latent [B, K, L] -> features [B, T, F].
  torch::Tensor decode(const torch::Tensor& hip, const torch::Tensor& latent);

  const ManifoldOptions& options() const { return options_; }

 private:
  ManifoldOptions options_;
  torch::nn::Linear encoder_input_{nullptr}, to_mean_{nullptr}, to_log_var_{nullptr};
  torch::nn::Linear hip_embedding_{nullptr}, latent_embedding_{nullptr}, output_{nullptr};
  torch::nn::TransformerEncoder encoder_{nullptr};
  torch::nn::TransformerDecoder decoder_{nullptr};
  PositionalEncoding positions_{nullptr};
  torch::Tensor latent_positions_;  // [K, 1, D] learned token embeddings.
};
TORCH_MODULE(Manifold);

// The KL divergence of the posterior from the unit Gaussian prior, averaged over the batch.
torch::Tensor kl_divergence(const LatentDistribution& posterior);

}  // namespace motionstyle::nn
