#include "core/train/stride_speed_loss.h"

namespace motionstyle {
namespace {

constexpr double kMovingCmPerFrame = 1.0;
// Profiles divide by the window's mean speed; below this (cm per frame) a near-still window's
// noise would be blown up.
constexpr double kLeastMeanSpeed = 0.5;

torch::Tensor speed_profile(const torch::Tensor& speed) {
  return speed / speed.mean(1, true).clamp_min(kLeastMeanSpeed);
}

}  // namespace

torch::Tensor ground_speed(const torch::Tensor& hip_cm) {
  const torch::Tensor planar = hip_cm.index_select(2, torch::tensor({0, 2}, torch::kInt64));
  // The epsilon keeps the square root's gradient finite where the hip stands still.
  return (planar.pow(2).sum(2) + 1e-6).sqrt();
}

torch::Tensor pairs_that_both_move(const torch::Tensor& style_hip_cm, const torch::Tensor& content_hip_cm) {
  const auto moves = [](const torch::Tensor& hip_cm) {
    return ground_speed(hip_cm).detach().mean(1) >= kMovingCmPerFrame;
  };
  return (moves(style_hip_cm) & moves(content_hip_cm)).to(torch::kFloat32);
}

torch::Tensor stride_speed_loss(const torch::Tensor& out_hip_cm, const torch::Tensor& style_hip_cm,
                                const torch::Tensor& content_hip_cm) {
  const torch::Tensor style_speed = ground_speed(style_hip_cm).detach();
  const torch::Tensor moving = pairs_that_both_move(style_hip_cm, content_hip_cm);
  const torch::Tensor per_pair = (speed_profile(ground_speed(out_hip_cm)) - speed_profile(style_speed)).pow(2).mean(1);
  return (per_pair * moving).sum() / moving.sum().clamp_min(1.0);
}

}  // namespace motionstyle
