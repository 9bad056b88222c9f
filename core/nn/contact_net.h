// f_delta (the paper's §3.1): a 1-D CNN from hip velocity to per-foot contact per frame.
#pragma once

#include <torch/torch.h>

#include <vector>

#include "core/nn/layers.h"

namespace motionstyle::nn {

struct ContactNetOptions {
  int64_t hip_channels = 4;  // Normalised hip velocity x, y, z and yaw rate.
  int64_t hidden = 64;
  int64_t kernel = 5;
  std::vector<int64_t> dilations = {1, 2, 4, 8};  // Receptive field ~1 s at 30 fps.
};

class ContactNetImpl : public torch::nn::Module {
 public:
  explicit ContactNetImpl(const ContactNetOptions& options = {});

  // hip [B, T, 4] (normalised) -> contact logits [B, T, 2] (left, right); sigmoid for
  // probabilities.
  torch::Tensor forward(const torch::Tensor& hip);

  const ContactNetOptions& options() const { return options_; }

 private:
  ContactNetOptions options_;
  torch::nn::Conv1d input_{nullptr}, output_{nullptr};
  torch::nn::ModuleList blocks_;
};
TORCH_MODULE(ContactNet);

}  // namespace motionstyle::nn
