// A CNN that tells the style of a window of motion: the judge for the style-accuracy metric.
#pragma once

#include <torch/torch.h>

namespace motionstyle::nn {

struct StyleClassifierOptions {
  int64_t feature_dim = 252;
  int64_t styles = 7;
  int64_t hidden = 128;
  double dropout = 0.2;
};

class StyleClassifierImpl : public torch::nn::Module {
 public:
  explicit StyleClassifierImpl(const StyleClassifierOptions& options = {});

  // features [B, T, F] (normalised) -> style logits [B, styles].
  torch::Tensor forward(const torch::Tensor& features);

  const StyleClassifierOptions& options() const { return options_; }

 private:
  StyleClassifierOptions options_;
  torch::nn::Conv1d conv1_{nullptr}, conv2_{nullptr}, conv3_{nullptr};
  torch::nn::Dropout dropout_{nullptr};
  torch::nn::Linear output_{nullptr};
};
TORCH_MODULE(StyleClassifier);

}  // namespace motionstyle::nn
