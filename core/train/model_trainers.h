// The ModelTrainer of each network: its losses (the paper's §3.3 where it gives them) and its
// validation metrics.
#pragma once

#include <memory>

#include "core/nn/contact_net.h"
#include "core/nn/manifold.h"
#include "core/nn/style_classifier.h"
#include "core/train/trainer.h"

namespace motionstyle {

// f_delta: binary cross-entropy on the contact labels. Each window's hip velocity is scaled by
// a random factor in [0.5, 1.5], so that contacts follow the shape of h, not its magnitude.
std::unique_ptr<ModelTrainer> make_contact_net_trainer(const nn::ContactNetOptions& options);

// The manifold: L1 reconstruction of the normalised features plus beta times the KL term
// (beta warmed up over the first tenth of training), plus spread_weight times the L1 distance
// between each feature's standard deviation over the window in the decoded and the real motion.
// No contact loss. The spread term is there because L1 alone lets the decoder hedge where the
// latent leaves the phase of a gesture uncertain, which shrinks its range (waves lost ~30%).
std::unique_ptr<ModelTrainer> make_manifold_trainer(const nn::ManifoldOptions& options, double beta,
                                                    double spread_weight = 0.0);

// Style classifier: cross-entropy over the style labels. With `mixup` > 0, that share of each
// batch's windows is blended with another window of the batch (features w and 1 - w, w drawn
// uniformly) and scored against both labels in those weights: a classifier trained on pure
// styles alone reads a motion between two styles as one of them, or a third, with certainty,
// so its probabilities say nothing about a style mix (StyleSource::mix).
std::unique_ptr<ModelTrainer> make_style_classifier_trainer(const nn::StyleClassifierOptions& options,
                                                            double mixup = 0.0);

}  // namespace motionstyle
