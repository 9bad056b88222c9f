// Training the transfer network against the frozen manifold decoder and contact net, with the
// paper's losses (Eq. 1-5): L = L_rec + 0.5 L_cyc + 0.5 L_tj + 0.5 L_ctt, alpha_tj = 0.2.
#pragma once

#include <memory>

#include "core/nn/model_bundle.h"
#include "core/nn/transfer_net.h"
#include "core/train/trainer.h"

namespace motionstyle {

// `frozen` supplies the manifold decoder, f_delta and (for evaluation) the style classifier.
// `style_weight` > 0 adds the paper's L_style (Eq. 4) with that weight; the paper's tables
// leave it out.
std::unique_ptr<ModelTrainer> make_transfer_net_trainer(const nn::TransferNetOptions& options,
                                                        std::shared_ptr<const nn::ModelBundle> frozen,
                                                        double style_weight = 0.0);

}  // namespace motionstyle
