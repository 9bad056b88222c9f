// Small, untrained versions of the three networks the transfer net trains against, saved for
// ModelBundle::Load: enough for tests of what runs on top of them, fast to build.
#pragma once

#include <stdexcept>
#include <string>

#include "core/nn/checkpoint.h"
#include "core/nn/contact_net.h"
#include "core/nn/manifold.h"
#include "core/nn/model_options.h"
#include "core/nn/style_classifier.h"
#include "core/train/trainer.h"

namespace motionstyle::testing {

// Writes contact_net.ckpt, manifold.ckpt and style_classifier.ckpt into `directory` (which
// must exist), stamped with `data`'s hash and statistics. Throws if a file cannot be written.
inline void save_tiny_frozen_models(const TrainingSet& data, const std::string& directory) {
  nn::ContactNet contact;
  nn::ManifoldOptions mo;
  mo.model_dim = 32;
  mo.feedforward = 64;
  mo.encoder_layers = 1;
  mo.decoder_layers = 1;
  nn::Manifold manifold(mo);
  nn::StyleClassifierOptions so;
  so.styles = static_cast<int64_t>(data.cache().styles.size());
  nn::StyleClassifier classifier(so);
  const auto saved = [](const Status& s) {
    if (!s.ok()) throw std::runtime_error(s.message());
  };
  saved(nn::save_checkpoint(directory + "/contact_net.ckpt",
                            checkpoint_info_for(data, "contact_net", nn::to_json(contact->options())), *contact));
  saved(nn::save_checkpoint(directory + "/manifold.ckpt", checkpoint_info_for(data, "manifold", nn::to_json(mo)), *manifold));
  saved(nn::save_checkpoint(directory + "/style_classifier.ckpt",
                            checkpoint_info_for(data, "style_classifier", nn::to_json(so)), *classifier));
}

}  // namespace motionstyle::testing
