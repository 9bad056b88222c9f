// Hyper-parameters of each network to and from the JSON kept in checkpoint headers.
#pragma once

#include <string>

#include "core/motion/status.h"
#include "core/nn/contact_net.h"
#include "core/nn/manifold.h"
#include "core/nn/style_classifier.h"
#include "core/nn/transfer_net.h"

namespace motionstyle::nn {

std::string to_json(const ContactNetOptions& options);
std::string to_json(const ManifoldOptions& options);
std::string to_json(const StyleClassifierOptions& options);
std::string to_json(const TransferNetOptions& options);

Result<ContactNetOptions> contact_net_options_from_json(const std::string& json);
Result<ManifoldOptions> manifold_options_from_json(const std::string& json);
Result<StyleClassifierOptions> style_classifier_options_from_json(const std::string& json);
Result<TransferNetOptions> transfer_net_options_from_json(const std::string& json);

}  // namespace motionstyle::nn
