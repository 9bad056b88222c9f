// Training the transfer network against the frozen manifold decoder and contact net, with the
// paper's losses (Eq. 1-5): L = L_rec + 0.5 L_cyc + 0.5 L_tj + 0.5 L_ctt, alpha_tj = 0.2.
#pragma once

#include <memory>

#include "core/nn/model_bundle.h"
#include "core/nn/transfer_net.h"
#include "core/train/trainer.h"

namespace motionstyle {

// `frozen` supplies the manifold decoder, f_delta and (for evaluation) the style classifier.
std::unique_ptr<ModelTrainer> make_transfer_net_trainer(const nn::TransferNetOptions& options,
                                                        std::shared_ptr<const nn::ModelBundle> frozen);

// proj(h): the ground path (x, z) integrated from hip velocity in cm per frame and yaw rate,
// [B, T, 4] -> [B, T, 2] cm, starting at the origin facing +z. Differentiable.
torch::Tensor project_hip_path(const torch::Tensor& hip_cm);

}  // namespace motionstyle
