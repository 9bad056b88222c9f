// Inference-only forward passes of libtorch's post-norm transformer layers (the options we
// build: ReLU, no masks, no final norm), on the layers' own weights. Batch-major throughout,
// one matrix product per projection, and no averaged attention weights (libtorch's
// MultiheadAttention always computes them; nothing here reads them). The same answers as the
// modules in eval mode, to float rounding, in fp32 and under bf16 autocast (tests).
#pragma once

#include <torch/torch.h>

namespace motionstyle::nn {

// sequence [T, B, D] -> [T, B, D], as encoder->forward(sequence) in eval mode.
torch::Tensor run_encoder(const torch::nn::TransformerEncoder& encoder, const torch::Tensor& sequence);

// queries [T, B, D], memory [K, B, D] -> [T, B, D], as decoder->forward(queries, memory).
torch::Tensor run_decoder(const torch::nn::TransformerDecoder& decoder, const torch::Tensor& queries,
                          const torch::Tensor& memory);

}  // namespace motionstyle::nn
