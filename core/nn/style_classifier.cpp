#include "core/nn/style_classifier.h"

namespace motionstyle::nn {

StyleClassifierImpl::StyleClassifierImpl(const StyleClassifierOptions& o) : options_(o) {
  using torch::nn::Conv1dOptions;
  conv1_ = register_module("conv1", torch::nn::Conv1d(Conv1dOptions(o.feature_dim, o.hidden, 5).stride(2).padding(2)));
  conv2_ = register_module("conv2", torch::nn::Conv1d(Conv1dOptions(o.hidden, o.hidden, 5).stride(2).padding(2)));
  conv3_ = register_module("conv3", torch::nn::Conv1d(Conv1dOptions(o.hidden, o.hidden, 3).padding(1)));
  dropout_ = register_module("dropout", torch::nn::Dropout(o.dropout));
  output_ = register_module("output", torch::nn::Linear(o.hidden, o.styles));
}

torch::Tensor StyleClassifierImpl::forward(const torch::Tensor& features) {
  torch::Tensor x = torch::leaky_relu(conv1_(features.transpose(1, 2)), 0.2);
  x = torch::leaky_relu(conv2_(x), 0.2);
  x = torch::leaky_relu(conv3_(x), 0.2);
  return output_(dropout_(x.mean(2)));
}

}  // namespace motionstyle::nn
