#include "core/nn/model_bundle.h"

#include <filesystem>
#include <future>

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

// One model file read, checked and loaded into a network built from its hyper-parameters.
template <typename Net, typename ReadOptions>
Status load_network(const std::string& path, const std::string& tag, ReadOptions read_options, Net* net,
                    CheckpointInfo* info) {
  auto file = read_checkpoint(path);
  if (!file.ok()) return file.status();
  if (file.value().info.tag != tag) {
    return Status::Error(path + " holds a " + file.value().info.tag + " model, not a " + tag);
  }
  if (file.value().info.joints != feature_joint_names()) {
    return Status::Error(path + " was built for another skeleton than this build's model skeleton");
  }
  auto options = read_options(file.value().info.hyper_parameters);
  if (!options.ok()) return Status::Error(path + ": " + options.message());
  *net = Net(options.value());
  if (Status s = load_checkpoint_weights(file.value(), tag, **net); !s.ok()) return s;
  (*net)->eval();
  *info = std::move(file.value().info);
  return Status::Ok();
}

}  // namespace

Result<std::shared_ptr<const ModelBundle>> ModelBundle::Load(const std::string& directory) {
  auto bundle = std::make_shared<ModelBundle>();
  const auto path_of = [&](const std::string& tag) {
    return (std::filesystem::path(directory) / (tag + ".ckpt")).string();
  };
  const std::string transfer_path = path_of("transfer_net");
  const bool has_transfer_net = std::filesystem::exists(transfer_path);
  // Loading is most of a server's start-up: the two largest networks each take a thread, with a
  // small one each (about a million parameters a side).
  CheckpointInfo contact_info, manifold_info, classifier_info, transfer_info;
  auto manifold_side = std::async(std::launch::async, [&] {
    if (Status s = load_network(path_of("contact_net"), "contact_net", contact_net_options_from_json,
                                &bundle->contact_net_, &contact_info);
        !s.ok()) {
      return s;
    }
    return load_network(path_of("manifold"), "manifold", manifold_options_from_json, &bundle->manifold_, &manifold_info);
  });
  Status this_side = load_network(path_of("style_classifier"), "style_classifier", style_classifier_options_from_json,
                                  &bundle->style_classifier_, &classifier_info);
  if (this_side.ok() && has_transfer_net) {
    this_side = load_network(transfer_path, "transfer_net", transfer_net_options_from_json, &bundle->transfer_net_,
                             &transfer_info);
  }
  if (Status s = manifold_side.get(); !s.ok()) return s;
  if (!this_side.ok()) return this_side;

  bundle->infos_ = {contact_info, manifold_info, classifier_info};
  if (has_transfer_net) bundle->infos_.push_back(transfer_info);
  bundle->info_ = contact_info;
  const std::vector<std::string> paths{path_of("contact_net"), path_of("manifold"), path_of("style_classifier"), transfer_path};
  for (size_t i = 1; i < bundle->infos_.size(); ++i) {
    if (Status s = check_fits(bundle->info_, bundle->infos_[i], paths[i]); !s.ok()) return s;
  }
  const nn::ManifoldOptions& manifold = bundle->manifold_->options();
  if (manifold.feature_dim != static_cast<int64_t>(bundle->info_.features.dimension())) {
    return Status::Error(path_of("manifold") + ": its feature size does not match the statistics");
  }
  if (has_transfer_net) {
    const nn::TransferNetOptions& transfer = bundle->transfer_net_->options();
    if (transfer.latent_tokens != manifold.latent_tokens || transfer.latent_dim != manifold.latent_dim) {
      return Status::Error(transfer_path + ": its latent does not match the manifold's");
    }
  }
  return std::shared_ptr<const ModelBundle>(std::move(bundle));
}

}  // namespace motionstyle::nn
