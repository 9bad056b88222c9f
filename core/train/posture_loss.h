// The posture of a window as a posture-only style classifier sees it, and a loss on it: per
// joint, the mean and the spread over the window of its local-frame position (relative to the
// hips' ground point, in the body's facing frame). Velocities and root motion are left out on
// purpose: this is what must change for a style to read in a still frame.
#pragma once

#include <torch/torch.h>

#include "core/motion/features.h"

namespace motionstyle {

class PostureMeasure {
 public:
  // `features`: the training set's normalisation statistics, to read positions back in cm.
  explicit PostureMeasure(const NormalizationStats& features);

  // Normalised features [B, T, F] -> [B, 2, J, 3]: per joint and axis, the mean and the
  // standard deviation over time of the local-frame position, in cm.
  torch::Tensor statistics(const torch::Tensor& features) const;
  // Normalised features [B, T, F] -> each joint's local-frame position per frame [B, T, J, 3], cm.
  torch::Tensor positions_cm(const torch::Tensor& features) const;
  // Those positions -> the statistics as statistics() gives them.
  static torch::Tensor statistics_of_positions(const torch::Tensor& positions_cm);

 private:
  torch::Tensor position_mean_, position_std_;  // [1, 1, J, 3] each.
};

// Per statistic, how much it varies between performances of one thing: the pooled standard
// deviation of `statistics` ([N, 2, J, 3]) within the groups given by `group` ([N] int64; windows
// of one content, style and mirroring), floored at `floor_cm`. A style classifier on these
// statistics reads a difference in about these units, whatever its scale in cm: the hands'
// range differs by 10 cm where a lean differs by 2. -> [1, 2, J, 3].
torch::Tensor within_group_spread(const torch::Tensor& statistics, const torch::Tensor& group,
                                  double floor_cm = 1.0);

// Mean absolute difference of two windows' posture statistics (from PostureMeasure), in units of
// 10 cm, averaged over the windows whose `weight` ([B], 0 or 1) is 1; 0 if none is. The spreads'
// differences count `spread_weight` times the means'.
torch::Tensor posture_loss(const torch::Tensor& statistics, const torch::Tensor& target_statistics,
                           const torch::Tensor& weight, double spread_weight = 1.0);

// The same windows' mean squared difference, each statistic in its own unit (`units`, [1, 2, J,
// 3], from within_group_spread): a diagonal Gaussian's negative log-likelihood, up to constants.
torch::Tensor gaussian_posture_loss(const torch::Tensor& statistics, const torch::Tensor& target_statistics,
                                    const torch::Tensor& weight, const torch::Tensor& units);

}  // namespace motionstyle
