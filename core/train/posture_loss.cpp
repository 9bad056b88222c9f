#include "core/train/posture_loss.h"

#include <algorithm>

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

torch::Tensor PostureMeasure::positions_cm(const torch::Tensor& features) const {
  return positions_of(features) * position_std_ + position_mean_;
}

torch::Tensor PostureMeasure::statistics_of_positions(const torch::Tensor& cm) {
  return torch::stack({cm.mean(1), cm.std(1, /*unbiased=*/false)}, 1);
}

torch::Tensor PostureMeasure::statistics(const torch::Tensor& features) const {
  return statistics_of_positions(positions_cm(features));
}

torch::Tensor within_group_spread(const torch::Tensor& statistics, const torch::Tensor& group,
                                  double floor_cm) {
  const auto [keys, index] = torch::_unique(group, /*sorted=*/true, /*return_inverse=*/true);
  const int64_t groups = keys.size(0), n = statistics.size(0);
  const torch::Tensor flat = statistics.reshape({n, -1}).to(torch::kFloat64);
  const torch::Tensor sums = torch::zeros({groups, flat.size(1)}, flat.options()).index_add_(0, index, flat);
  const torch::Tensor counts = torch::zeros({groups}, flat.options()).index_add_(0, index, torch::ones({n}, flat.options()));
  const torch::Tensor deviations = flat - (sums / counts.unsqueeze(1)).index_select(0, index);
  // Pooled: each group's mean costs one degree of freedom.
  const double freedom = std::max<double>(1.0, static_cast<double>(n - groups));
  const torch::Tensor spread = (deviations.pow(2).sum(0) / freedom).sqrt().clamp_min(floor_cm);
  return spread.to(torch::kFloat32).reshape({1, statistics.size(1), statistics.size(2), statistics.size(3)});
}

namespace {

torch::Tensor mean_over_found(const torch::Tensor& per_window, const torch::Tensor& weight) {
  return (per_window * weight).sum() / weight.sum().clamp_min(1.0);
}

}  // namespace

torch::Tensor posture_loss(const torch::Tensor& statistics, const torch::Tensor& target_statistics,
                           const torch::Tensor& weight, double spread_weight) {
  // Statistic 0 is the mean, 1 the spread; the two factors average 1, so weight 1 is plain L1.
  const torch::Tensor factors = torch::tensor({2.0 / (1.0 + spread_weight), 2.0 * spread_weight / (1.0 + spread_weight)},
                                              statistics.options()).view({1, 2, 1, 1});
  const torch::Tensor difference = (statistics - target_statistics).abs() * factors;
  return mean_over_found(difference.mean({1, 2, 3}) / 10.0, weight);
}

torch::Tensor gaussian_posture_loss(const torch::Tensor& statistics, const torch::Tensor& target_statistics,
                                    const torch::Tensor& weight, const torch::Tensor& units) {
  return mean_over_found(((statistics - target_statistics) / units).pow(2).mean({1, 2, 3}), weight);
}

}  // namespace motionstyle
