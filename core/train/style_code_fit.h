// A style by example given a code of its own: the transfer network's style code z_s fitted, the
// networks frozen, so that the network performs the training contents the way the style's real
// takes do (their posture). The network reads a clip of a style it never learnt as a nearby
// learnt style (dataset 1's angry walk as dataset 2's normal); a code found by descent on the
// style's takes reaches what the decoder can do for that style, 128 numbers per style.
#pragma once

#include <string>
#include <vector>

#include "core/motion/status.h"
#include "core/nn/model_bundle.h"
#include "core/train/training_set.h"

namespace motionstyle {

struct StyleCodeFitOptions {
  int steps = 300;
  int batch = 32;       // Pairs per step: content windows with a take of theirs in the style.
  double rate = 0.02;   // Adam's, on the code.
  unsigned seed = 5;
};

struct StyleCodeFit {
  std::string style;
  std::vector<float> code;  // z_s, style_dim numbers.
  // The posture loss (posture_loss.h: mean absolute difference of per-joint mean and spread, in
  // units of 10 cm) of the network's performance against the real take, with the code the
  // network reads off the style's own windows (its start) and with the fitted one: on training
  // pairs, and on pairs whose target is a validation take of the style.
  double train_before = 0, train_after = 0, validation_before = 0, validation_after = 0;
  long validation_pairs = 0;
};

// `style`: a label of `data`'s cache. `data` must be normalised as `models` were trained
// (TrainingSet with the models' pinned statistics).
Result<StyleCodeFit> fit_style_code(const nn::ModelBundle& models, const TrainingSet& data, const std::string& style,
                                    const StyleCodeFitOptions& options = {});

// The fit as the engine reads it beside a style clip (NAME.code.json): {"style", "code",
// "figures"}.
std::string style_code_json(const StyleCodeFit& fit, const StyleCodeFitOptions& options,
                            const std::string& data_hash);

}  // namespace motionstyle
