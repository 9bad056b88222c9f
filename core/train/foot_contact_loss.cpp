#include "core/train/foot_contact_loss.h"

#include <algorithm>

namespace motionstyle {

FootSpeed::FootSpeed(const NormalizationStats& features) {
  const std::vector<std::string>& names = feature_joint_names();
  std::vector<int64_t> dims;
  for (const char* joint : {"Foot_L", "Toes_L", "Foot_R", "Toes_R"}) {
    const int j = static_cast<int>(std::find(names.begin(), names.end(), joint) - names.begin());
    for (int k = 9; k < 12; ++k) dims.push_back(static_cast<int64_t>(j) * kFeaturesPerJoint + k);  // velocity
  }
  index_ = torch::tensor(dims);
  mean_ = torch::tensor(features.mean()).index_select(0, index_);
  std_ = torch::tensor(features.std()).index_select(0, index_);
}

torch::Tensor FootSpeed::speeds(const torch::Tensor& features) const {
  const torch::Tensor velocity = features.index_select(-1, index_) * std_ + mean_;  // [B, T, 12]
  const auto sizes = velocity.sizes();
  const torch::Tensor per_joint = (velocity.reshape({sizes[0], sizes[1], 4, 3}).pow(2).sum(-1) + 1e-6).sqrt();
  return per_joint.reshape({sizes[0], sizes[1], 2, 2}).mean(-1);
}

torch::Tensor planted_foot_loss(const torch::Tensor& speeds, const torch::Tensor& contact) {
  const torch::Tensor weight = contact.detach();
  return (weight * speeds).sum() / weight.sum().clamp_min(1.0);
}

}  // namespace motionstyle
