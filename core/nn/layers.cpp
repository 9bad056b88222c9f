#include "core/nn/layers.h"

#include <cmath>

namespace motionstyle::nn {

PositionalEncodingImpl::PositionalEncodingImpl(int64_t model_dim, int64_t max_frames) {
  torch::Tensor table = torch::zeros({max_frames, 1, model_dim});
  auto accessor = table.accessor<float, 3>();
  for (int64_t t = 0; t < max_frames; ++t) {
    for (int64_t i = 0; i < model_dim; i += 2) {
      const double rate = std::pow(10000.0, -static_cast<double>(i) / model_dim);
      accessor[t][0][i] = static_cast<float>(std::sin(t * rate));
      if (i + 1 < model_dim) accessor[t][0][i + 1] = static_cast<float>(std::cos(t * rate));
    }
  }
  table_ = register_buffer("table", table);
}

torch::Tensor PositionalEncodingImpl::forward(const torch::Tensor& sequence) {
  return sequence + table_.slice(0, 0, sequence.size(0));
}

ResidualConvImpl::ResidualConvImpl(int64_t channels, int64_t kernel, int64_t dilation) {
  const int64_t padding = (kernel - 1) / 2 * dilation;
  first_ = register_module(
      "first", torch::nn::Conv1d(torch::nn::Conv1dOptions(channels, channels, kernel)
                                     .padding(padding).dilation(dilation).padding_mode(torch::kReplicate)));
  second_ = register_module(
      "second", torch::nn::Conv1d(torch::nn::Conv1dOptions(channels, channels, 1)));
}

torch::Tensor ResidualConvImpl::forward(const torch::Tensor& x) {
  return x + second_(torch::relu(first_(x)));
}

torch::nn::TransformerEncoder transformer_encoder(int64_t model_dim, int64_t heads,
                                                  int64_t feedforward, double dropout, int64_t layers) {
  return torch::nn::TransformerEncoder(torch::nn::TransformerEncoderOptions(
      torch::nn::TransformerEncoderLayerOptions(model_dim, heads).dim_feedforward(feedforward).dropout(dropout),
      layers));
}

torch::nn::TransformerDecoder transformer_decoder(int64_t model_dim, int64_t heads,
                                                  int64_t feedforward, double dropout, int64_t layers) {
  return torch::nn::TransformerDecoder(torch::nn::TransformerDecoderOptions(
      torch::nn::TransformerDecoderLayerOptions(model_dim, heads).dim_feedforward(feedforward).dropout(dropout),
      layers));
}

torch::Tensor adaptive_instance_norm(const torch::Tensor& content, const torch::Tensor& scale,
                                     const torch::Tensor& shift) {
  const torch::Tensor mean = content.mean(2, /*keepdim=*/true);
  const torch::Tensor std = (content.var(2, /*unbiased=*/false, /*keepdim=*/true) + 1e-5).sqrt();
  return (content - mean) / std * (1 + scale.unsqueeze(2)) + shift.unsqueeze(2);
}

}  // namespace motionstyle::nn
