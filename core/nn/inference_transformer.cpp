#include "core/nn/inference_transformer.h"

#include <cmath>
#include <stdexcept>

namespace motionstyle::nn {
namespace {

// rows [N, in] -> [N, out] through `linear`'s weights: one addmm.
torch::Tensor project(const torch::nn::Linear& linear, const torch::Tensor& rows) {
  return torch::addmm(linear->bias, rows, linear->weight.t());
}

torch::Tensor layer_norm(const torch::nn::LayerNorm& norm, const torch::Tensor& rows) {
  const auto& o = norm->options;
  return torch::layer_norm(rows, o.normalized_shape(), norm->weight, norm->bias, o.eps());
}

// Multi-head attention of queries [B, Tq, D] over keys and values [B, Tk, D] (already
// projected), then the output projection: -> [B * Tq, D].
torch::Tensor attend(const torch::nn::MultiheadAttention& attention, const torch::Tensor& q,
                     const torch::Tensor& k, const torch::Tensor& v) {
  const int64_t batch = q.size(0), tq = q.size(1), tk = k.size(1), d = q.size(2);
  const int64_t heads = attention->options.num_heads(), head_dim = d / heads;
  const auto split = [&](const torch::Tensor& x, int64_t t) { return x.view({batch, t, heads, head_dim}).transpose(1, 2); };
  const torch::Tensor scores =
      torch::matmul(split(q, tq) * (1.0 / std::sqrt(static_cast<double>(head_dim))), split(k, tk).transpose(2, 3));
  const torch::Tensor mixed = torch::matmul(torch::softmax(scores, -1), split(v, tk));  // [B, H, Tq, hd]
  return project(attention->out_proj, mixed.transpose(1, 2).reshape({batch * tq, d}));
}

torch::Tensor self_attention(const torch::nn::MultiheadAttention& attention, const torch::Tensor& rows, int64_t batch,
                             int64_t frames) {
  const torch::Tensor qkv = torch::addmm(attention->in_proj_bias, rows, attention->in_proj_weight.t())
                                .view({batch, frames, 3 * rows.size(1)});
  const auto parts = qkv.chunk(3, 2);
  return attend(attention, parts[0], parts[1], parts[2]);
}

torch::Tensor cross_attention(const torch::nn::MultiheadAttention& attention, const torch::Tensor& rows, int64_t batch,
                              int64_t frames, const torch::Tensor& memory_rows, int64_t memory_frames) {
  const int64_t d = rows.size(1);
  const torch::Tensor& w = attention->in_proj_weight;
  const torch::Tensor& b = attention->in_proj_bias;
  const torch::Tensor q = torch::addmm(b.narrow(0, 0, d), rows, w.narrow(0, 0, d).t()).view({batch, frames, d});
  const torch::Tensor kv = torch::addmm(b.narrow(0, d, 2 * d), memory_rows, w.narrow(0, d, 2 * d).t())
                               .view({batch, memory_frames, 2 * d});
  const auto parts = kv.chunk(2, 2);
  return attend(attention, q, parts[0], parts[1]);
}

torch::Tensor feed_forward(const torch::nn::Linear& first, const torch::nn::Linear& second, const torch::Tensor& rows) {
  return project(second, project(first, rows).relu_());
}

void check_supported(const torch::nn::activation_t& activation, const torch::nn::AnyModule& final_norm) {
  if (!c10::get_if<torch::enumtype::kReLU>(&activation) || !final_norm.is_empty()) {
    throw std::invalid_argument("run_encoder/run_decoder take ReLU layers without a final norm only");
  }
}

// [T, B, D] -> batch-major rows [B * T, D].
torch::Tensor to_rows(const torch::Tensor& sequence) {
  return sequence.transpose(0, 1).reshape({-1, sequence.size(2)});
}

torch::Tensor from_rows(const torch::Tensor& rows, int64_t batch, int64_t frames) {
  return rows.view({batch, frames, rows.size(1)}).transpose(0, 1);
}

}  // namespace

torch::Tensor run_encoder(const torch::nn::TransformerEncoder& encoder, const torch::Tensor& sequence) {
  const int64_t frames = sequence.size(0), batch = sequence.size(1);
  torch::Tensor x = to_rows(sequence);
  for (const auto& module : *encoder->layers) {
    const auto& layer = *module->as<torch::nn::TransformerEncoderLayerImpl>();
    check_supported(layer.options.activation(), encoder->norm);
    x = layer_norm(layer.norm1, x + self_attention(layer.self_attn, x, batch, frames));
    x = layer_norm(layer.norm2, x + feed_forward(layer.linear1, layer.linear2, x));
  }
  return from_rows(x, batch, frames);
}

torch::Tensor run_decoder(const torch::nn::TransformerDecoder& decoder, const torch::Tensor& queries,
                          const torch::Tensor& memory) {
  const int64_t frames = queries.size(0), batch = queries.size(1), memory_frames = memory.size(0);
  torch::Tensor x = to_rows(queries);
  const torch::Tensor memory_rows = to_rows(memory);
  for (const auto& module : *decoder->layers) {
    const auto& layer = *module->as<torch::nn::TransformerDecoderLayerImpl>();
    check_supported(layer.options.activation(), decoder->norm);
    x = layer_norm(layer.norm1, x + self_attention(layer.self_attn, x, batch, frames));
    x = layer_norm(layer.norm2, x + cross_attention(layer.multihead_attn, x, batch, frames, memory_rows, memory_frames));
    x = layer_norm(layer.norm3, x + feed_forward(layer.linear1, layer.linear2, x));
  }
  return from_rows(x, batch, frames);
}

}  // namespace motionstyle::nn
