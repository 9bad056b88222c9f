#include <gtest/gtest.h>

#include "core/nn/inference_transformer.h"
#include "core/nn/layers.h"
#include "core/nn/precision.h"

namespace motionstyle::nn {
namespace {

constexpr int64_t kDim = 32, kHeads = 4, kFeedforward = 48, kLayers = 2;

double largest_difference(const torch::Tensor& a, const torch::Tensor& b) {
  return (a - b).abs().max().item<double>();
}

TEST(InferenceTransformer, TheEncoderAnswersAsTheModuleDoes) {
  torch::manual_seed(3);
  torch::nn::TransformerEncoder encoder = transformer_encoder(kDim, kHeads, kFeedforward, 0.1, kLayers);
  encoder->eval();
  const torch::Tensor x = torch::randn({20, 3, kDim});  // [T, B, D]
  const torch::Tensor expected = encoder->forward(x);
  const torch::Tensor ours = run_encoder(encoder, x);
  EXPECT_EQ(ours.sizes(), expected.sizes());
  EXPECT_LT(largest_difference(ours, expected), 1e-5);
  EXPECT_GT(expected.abs().mean().item<double>(), 0.1);  // Not trivially zero.
}

TEST(InferenceTransformer, TheDecoderAnswersAsTheModuleDoes) {
  torch::manual_seed(4);
  torch::nn::TransformerDecoder decoder = transformer_decoder(kDim, kHeads, kFeedforward, 0.1, kLayers + 1);
  decoder->eval();
  const torch::Tensor queries = torch::randn({20, 3, kDim}), memory = torch::randn({4, 3, kDim});
  const torch::Tensor expected = decoder->forward(queries, memory);
  EXPECT_LT(largest_difference(run_decoder(decoder, queries, memory), expected), 1e-5);
}

TEST(InferenceTransformer, UnderBf16AutocastItAnswersAsTheModuleDoes) {
  // The residual sums bring the bf16 projections back to fp32 for the norms, as in the modules.
  torch::manual_seed(6);
  torch::nn::TransformerDecoder decoder = transformer_decoder(kDim, kHeads, kFeedforward, 0.1, kLayers);
  decoder->eval();
  const torch::Tensor queries = torch::randn({20, 3, kDim}), memory = torch::randn({4, 3, kDim});
  const ScopedBf16Autocast bf16(true);
  const torch::Tensor expected = decoder->forward(queries, memory);
  const torch::Tensor ours = run_decoder(decoder, queries, memory);
  EXPECT_EQ(ours.scalar_type(), expected.scalar_type());
  EXPECT_LT(largest_difference(ours, expected), 0.05);  // bf16 keeps 8 bits of mantissa.
}

TEST(InferenceTransformer, GradientsReachTheInputsAsThroughTheModule) {
  // Contact editing differentiates through the decoder with respect to its inputs.
  torch::manual_seed(5);
  torch::nn::TransformerDecoder decoder = transformer_decoder(kDim, kHeads, kFeedforward, 0.1, kLayers);
  decoder->eval();
  const torch::Tensor weights = torch::randn({20, 3, kDim}), start = torch::randn({20, 3, kDim});
  const auto gradient = [&](bool ours) {
    const torch::Tensor queries = start.clone().requires_grad_();
    const torch::Tensor memory = torch::ones({4, 3, kDim});
    const torch::Tensor out = ours ? run_decoder(decoder, queries, memory) : decoder->forward(queries, memory);
    (out * weights).sum().backward();
    return queries.grad();
  };
  EXPECT_LT(largest_difference(gradient(true), gradient(false)), 1e-4);
}

}  // namespace
}  // namespace motionstyle::nn
