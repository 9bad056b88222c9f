// The parts of a ModelTrainer that depend only on the network's type.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/nn/model_options.h"
#include "core/train/trainer.h"

namespace motionstyle {

template <typename Net>
class NetworkTrainer : public ModelTrainer {
 public:
  NetworkTrainer(std::string tag, Net net) : tag_(std::move(tag)), net_(std::move(net)) {}
  std::string tag() const override { return tag_; }
  std::string hyper_parameters() const override { return nn::to_json(net_->options()); }
  torch::nn::Module& module() override { return *net_; }
  std::vector<torch::Tensor> parameters() override { return net_->parameters(); }

 protected:
  std::string tag_;
  Net net_;
};

}  // namespace motionstyle
