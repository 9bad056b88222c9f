// How much of each style's posture the frozen manifold can carry when the hip velocity is held
// to another clip's: the latent (and, in some variants, parts of the hip velocity) is fitted by
// gradient descent to a real window of the content in the target style, so the figures bound
// what any transfer network could reach on top of that hip velocity. This separates "the
// network does not find the latent" from "no latent does it with this h".
#pragma once

#include <string>
#include <vector>

#include "core/nn/model_bundle.h"
#include "core/train/training_set.h"

namespace motionstyle {

struct ManifoldProbeOptions {
  int steps = 150;          // Adam steps per batch of pairs.
  double rate = 0.05;       // On the latent and on the free parts of the hip velocity.
  int max_batches = 0;      // 0: every validation window once as content; else this many batches that had pairs.
  std::vector<std::string> styles;  // Target styles to probe (empty: every style of the models).
  int variants = 0;         // Only the first N hip-velocity variants (0: all five).

  unsigned seed = 3;        // Draws the target windows.
};

// A markdown table, one row per hip-velocity variant and target style: the posture error
// (mean absolute difference of per-joint mean and spread, cm) before and after fitting, the
// fitted output's spread against the target's.
std::string probe_manifold_posture(const nn::ModelBundle& models, const TrainingSet& data,
                                   const ManifoldProbeOptions& options = {});

}  // namespace motionstyle
