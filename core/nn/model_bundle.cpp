#include "core/nn/model_bundle.h"

#include <filesystem>

#include "core/nn/model_options.h"

namespace motionstyle::nn {
namespace {

// Models of one bundle must agree on everything that shapes their inputs.
Status check_fits(const CheckpointInfo& first, const CheckpointInfo& other, const std::string& path) {
  const auto mismatch = [&](const std::string& what) {
    return Status::Error(path + " does not fit the " + first.tag + " model: different " + what);
  };
  if (other.joints != first.joints) return mismatch("skeleton (feature joints)");
  if (other.styles != first.styles) return mismatch("style labels");
  if (other.data_hash != first.data_hash) return mismatch("training data (hash " + other.data_hash + " against " + first.data_hash + ")");
  if (other.features.mean() != first.features.mean() || other.features.std() != first.features.std() ||
      other.hip_scale != first.hip_scale) {
    return mismatch("normalisation statistics");
  }
  if (other.window != first.window) return mismatch("window length");
  return Status::Ok();
}

}  // namespace

Result<std::shared_ptr<const ModelBundle>> ModelBundle::Load(const std::string& directory) {
  auto bundle = std::make_shared<ModelBundle>();
  const auto path_of = [&](const std::string& tag) {
    return (std::filesystem::path(directory) / (tag + ".ckpt")).string();
  };
  for (const std::string tag : {"contact_net", "manifold", "style_classifier"}) {
    const std::string path = path_of(tag);
    auto info = read_checkpoint_info(path);
    if (!info.ok()) return info.status();
    if (info.value().tag != tag) {
      return Status::Error(path + " holds a " + info.value().tag + " model, not a " + tag);
    }
    if (info.value().joints != feature_joint_names()) {
      return Status::Error(path + " was built for another skeleton than this build's model skeleton");
    }
    if (!bundle->infos_.empty()) {
      if (Status s = check_fits(bundle->infos_.front(), info.value(), path); !s.ok()) return s;
    }
    bundle->infos_.push_back(info.value());
  }
  bundle->info_ = bundle->infos_.front();
  const int64_t feature_dim = static_cast<int64_t>(bundle->info_.features.dimension());

  auto contact_options = contact_net_options_from_json(bundle->infos_[0].hyper_parameters);
  if (!contact_options.ok()) return Status::Error(path_of("contact_net") + ": " + contact_options.message());
  bundle->contact_net_ = ContactNet(contact_options.value());

  auto manifold_options = manifold_options_from_json(bundle->infos_[1].hyper_parameters);
  if (!manifold_options.ok()) return Status::Error(path_of("manifold") + ": " + manifold_options.message());
  if (manifold_options.value().feature_dim != feature_dim) {
    return Status::Error(path_of("manifold") + ": its feature size does not match the statistics");
  }
  bundle->manifold_ = Manifold(manifold_options.value());

  auto classifier_options = style_classifier_options_from_json(bundle->infos_[2].hyper_parameters);
  if (!classifier_options.ok()) return Status::Error(path_of("style_classifier") + ": " + classifier_options.message());
  bundle->style_classifier_ = StyleClassifier(classifier_options.value());

  if (Status s = load_checkpoint_weights(path_of("contact_net"), "contact_net", *bundle->contact_net_); !s.ok()) return s;
  if (Status s = load_checkpoint_weights(path_of("manifold"), "manifold", *bundle->manifold_); !s.ok()) return s;
  if (Status s = load_checkpoint_weights(path_of("style_classifier"), "style_classifier", *bundle->style_classifier_); !s.ok()) return s;
  const std::string transfer_path = path_of("transfer_net");
  if (std::filesystem::exists(transfer_path)) {
    auto info = read_checkpoint_info(transfer_path);
    if (!info.ok()) return info.status();
    if (Status s = check_fits(bundle->info_, info.value(), transfer_path); !s.ok()) return s;
    auto options = transfer_net_options_from_json(info.value().hyper_parameters);
    if (!options.ok()) return Status::Error(transfer_path + ": " + options.message());
    if (options.value().latent_tokens != manifold_options.value().latent_tokens ||
        options.value().latent_dim != manifold_options.value().latent_dim) {
      return Status::Error(transfer_path + ": its latent does not match the manifold's");
    }
    bundle->transfer_net_ = TransferNet(options.value());
    if (Status s = load_checkpoint_weights(transfer_path, "transfer_net", *bundle->transfer_net_); !s.ok()) return s;
    bundle->transfer_net_->eval();
    bundle->infos_.push_back(info.value());
  }
  bundle->contact_net_->eval();
  bundle->manifold_->eval();
  bundle->style_classifier_->eval();
  return std::shared_ptr<const ModelBundle>(std::move(bundle));
}

}  // namespace motionstyle::nn
