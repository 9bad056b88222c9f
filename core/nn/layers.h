// Building blocks shared by the networks.
#pragma once

#include <torch/torch.h>

namespace motionstyle::nn {

// Fixed sinusoidal positional encoding, added to [T, B, D] sequences.
class PositionalEncodingImpl : public torch::nn::Module {
 public:
  PositionalEncodingImpl(int64_t model_dim, int64_t max_frames);
  torch::Tensor forward(const torch::Tensor& sequence);  // [T, B, D] -> [T, B, D]

 private:
  torch::Tensor table_;  // [max_frames, 1, D], a buffer (saved with the weights).
};
TORCH_MODULE(PositionalEncoding);

// A residual block of two dilated 1-D convolutions over [B, C, T].
class ResidualConvImpl : public torch::nn::Module {
 public:
  ResidualConvImpl(int64_t channels, int64_t kernel, int64_t dilation);
  torch::Tensor forward(const torch::Tensor& x);

 private:
  torch::nn::Conv1d first_{nullptr}, second_{nullptr};
};
TORCH_MODULE(ResidualConv);

// Stacks of standard transformer layers (post-norm, ReLU), over [T, B, D] sequences.
torch::nn::TransformerEncoder transformer_encoder(int64_t model_dim, int64_t heads,
                                                  int64_t feedforward, double dropout, int64_t layers);
torch::nn::TransformerDecoder transformer_decoder(int64_t model_dim, int64_t heads,
                                                  int64_t feedforward, double dropout, int64_t layers);

// Adaptive instance normalisation: normalise each channel of [B, C, T] over time, then scale
// and shift it by the style's parameters [B, C] each.
torch::Tensor adaptive_instance_norm(const torch::Tensor& content, const torch::Tensor& scale,
                                     const torch::Tensor& shift);

}  // namespace motionstyle::nn
