#include "core/train/posture_loss.h"

namespace motionstyle {
namespace {

// [..., J * kFeaturesPerJoint] -> [..., J, 3]: the local position, the first three of each joint.
torch::Tensor positions_of(const torch::Tensor& per_joint_values) {
  std::vector<int64_t> shape = per_joint_values.sizes().vec();
  shape.back() /= kFeaturesPerJoint;
  shape.push_back(kFeaturesPerJoint);
  return per_joint_values.reshape(shape).narrow(-1, 0, 3);
}

}  // namespace

PostureMeasure::PostureMeasure(const NormalizationStats& features) {
  const auto tensor = [](const std::vector<float>& v) {
    return positions_of(torch::tensor(v)).reshape({1, 1, -1, 3}).clone();
  };
  position_mean_ = tensor(features.mean());
  position_std_ = tensor(features.std());
}

torch::Tensor PostureMeasure::statistics(const torch::Tensor& features) const {
  const torch::Tensor cm = positions_of(features) * position_std_ + position_mean_;  // [B, T, J, 3]
  return torch::stack({cm.mean(1), cm.std(1, /*unbiased=*/false)}, 1);
}

torch::Tensor posture_loss(const torch::Tensor& statistics, const torch::Tensor& target_statistics,
                           const torch::Tensor& weight) {
  const torch::Tensor per_window = (statistics - target_statistics).abs().mean({1, 2, 3}) / 10.0;
  return (per_window * weight).sum() / weight.sum().clamp_min(1.0);
}

}  // namespace motionstyle
