// The trained models of one directory (models/default), loaded once, checked to fit together,
// and shared read-only by every thread.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/motion/features.h"
#include "core/motion/status.h"
#include "core/nn/checkpoint.h"
#include "core/nn/contact_net.h"
#include "core/nn/manifold.h"
#include "core/nn/style_classifier.h"
#include "core/nn/transfer_net.h"

namespace motionstyle::nn {

class ModelBundle {
 public:
  // Loads contact_net.ckpt, manifold.ckpt and style_classifier.ckpt from `directory`, and
  // transfer_net.ckpt when it is there (it is trained last, against the others). Fails,
  // naming the file and the reason, when one is missing, corrupt, of another format version,
  // built for another skeleton, or trained on other data or statistics than the others.
  static Result<std::shared_ptr<const ModelBundle>> Load(const std::string& directory);

  // In eval mode. Their forward passes are safe to call from several threads at once under
  // torch::InferenceMode (no state is written).
  ContactNet contact_net() const { return contact_net_; }
  Manifold manifold() const { return manifold_; }
  StyleClassifier style_classifier() const { return style_classifier_; }
  // Empty (is_empty()) when the directory has no transfer_net.ckpt.
  TransferNet transfer_net() const { return transfer_net_; }

  // Shared by all the models of the bundle.
  const NormalizationStats& feature_stats() const { return info_.features; }
  const std::vector<float>& hip_scale() const { return info_.hip_scale; }
  const std::vector<std::string>& styles() const { return info_.styles; }
  const std::vector<std::string>& joints() const { return info_.joints; }
  int window() const { return info_.window; }
  const std::string& data_hash() const { return info_.data_hash; }
  // Each model's own header (steps, validation metrics, ...), by tag.
  const std::vector<CheckpointInfo>& infos() const { return infos_; }

 private:
  CheckpointInfo info_;
  std::vector<CheckpointInfo> infos_;
  ContactNet contact_net_{nullptr};
  Manifold manifold_{nullptr};
  StyleClassifier style_classifier_{nullptr};
  TransferNet transfer_net_{nullptr};
};

}  // namespace motionstyle::nn
