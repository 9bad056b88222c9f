// Planted feet in decoded motion: how fast each foot moves where the hip velocity says it
// touches the ground. A style loss may move the latent freely; this keeps the feet it changes
// from sliding (foot skating and the content's contacts are goals too).
#pragma once

#include <torch/torch.h>

#include "core/motion/features.h"

namespace motionstyle {

class FootSpeed {
 public:
  // `features`: the training set's normalisation statistics, to read velocities back in cm.
  explicit FootSpeed(const NormalizationStats& features);

  // Normalised features [B, T, F] -> [B, T, 2] (left, right): the mean speed of the foot's ankle
  // and toe, cm per frame at 30 fps.
  torch::Tensor speeds(const torch::Tensor& features) const;

 private:
  torch::Tensor index_;       // [12]: the velocity dimensions of Foot_L, Toes_L, Foot_R, Toes_R.
  torch::Tensor mean_, std_;  // [12] each.
};

// The contact-weighted mean foot speed (cm per frame): sum(contact * speed) / sum(contact).
// `contact` [B, T, 2] is a probability of touching (f_delta's), taken as fixed.
torch::Tensor planted_foot_loss(const torch::Tensor& speeds, const torch::Tensor& contact);

}  // namespace motionstyle
