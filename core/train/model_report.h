// The figures of the model card, measured on the validation split: ContactNet accuracy (also
// with h scaled), the manifold by the paper's Table 1 protocol, style-classifier accuracy.
#pragma once

#include <string>

#include "core/nn/model_bundle.h"
#include "core/train/training_set.h"

namespace motionstyle {

struct ReportOptions {
  int prior_samples = 20;  // Motions sampled from the prior per validation hip trajectory.
  uint64_t seed = 5;
};

// A JSON object of every figure, with the protocol's parameters beside them.
std::string measure_models(const nn::ModelBundle& models, const TrainingSet& data,
                           const ReportOptions& options = {});

}  // namespace motionstyle
