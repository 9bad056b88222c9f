#include "core/nn/contact_net.h"

namespace motionstyle::nn {

ContactNetImpl::ContactNetImpl(const ContactNetOptions& options) : options_(options) {
  input_ = register_module("input", torch::nn::Conv1d(torch::nn::Conv1dOptions(
                                        options.hip_channels, options.hidden, options.kernel)
                                        .padding(options.kernel / 2)
                                        .padding_mode(torch::kReplicate)));
  blocks_ = register_module("blocks", torch::nn::ModuleList());
  for (int64_t d : options.dilations) blocks_->push_back(ResidualConv(options.hidden, options.kernel, d));
  output_ = register_module("output",
                            torch::nn::Conv1d(torch::nn::Conv1dOptions(options.hidden, 2, 1)));
}

torch::Tensor ContactNetImpl::forward(const torch::Tensor& hip) {
  torch::Tensor x = torch::relu(input_(hip.transpose(1, 2)));
  for (const auto& block : *blocks_) x = torch::relu(block->as<ResidualConv>()->forward(x));
  return output_(x).transpose(1, 2);
}

}  // namespace motionstyle::nn
