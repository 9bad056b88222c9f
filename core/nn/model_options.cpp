#include "core/nn/model_options.h"

#include <nlohmann/json.hpp>

namespace motionstyle::nn {
namespace {

template <typename Options, typename Fill>
Result<Options> parse_options(const std::string& text, const char* what, Fill fill) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) {
    return Status::Error(std::string("the ") + what + " hyper-parameters are not a JSON object");
  }
  try {
    Options o;
    fill(j, o);
    return o;
  } catch (const nlohmann::json::exception& e) {
    return Status::Error(std::string("bad ") + what + " hyper-parameters: " + e.what());
  }
}

}  // namespace

std::string to_json(const ContactNetOptions& o) {
  return nlohmann::json{{"hip_channels", o.hip_channels}, {"hidden", o.hidden},
                        {"kernel", o.kernel}, {"dilations", o.dilations}}
      .dump();
}

std::string to_json(const ManifoldOptions& o) {
  return nlohmann::json{{"feature_dim", o.feature_dim},     {"hip_channels", o.hip_channels},
                        {"model_dim", o.model_dim},         {"heads", o.heads},
                        {"encoder_layers", o.encoder_layers}, {"decoder_layers", o.decoder_layers},
                        {"feedforward", o.feedforward},     {"latent_tokens", o.latent_tokens},
                        {"latent_dim", o.latent_dim},       {"max_frames", o.max_frames},
                        {"dropout", o.dropout}}
      .dump();
}

std::string to_json(const StyleClassifierOptions& o) {
  return nlohmann::json{{"feature_dim", o.feature_dim}, {"styles", o.styles},
                        {"hidden", o.hidden}, {"dropout", o.dropout}}
      .dump();
}

std::string to_json(const TransferNetOptions& o) {
  return nlohmann::json{{"feature_dim", o.feature_dim},     {"hip_channels", o.hip_channels},
                        {"style_dim", o.style_dim},         {"code_channels", o.code_channels},
                        {"model_dim", o.model_dim},         {"heads", o.heads},
                        {"layers", o.layers},               {"feedforward", o.feedforward},
                        {"latent_tokens", o.latent_tokens}, {"latent_dim", o.latent_dim},
                        {"max_frames", o.max_frames},       {"dropout", o.dropout},
                        {"style_to_output", o.style_to_output},
                        {"trajectory_smoothing", o.trajectory_smoothing}}
      .dump();
}

Result<TransferNetOptions> transfer_net_options_from_json(const std::string& text) {
  return parse_options<TransferNetOptions>(text, "transfer net", [](const nlohmann::json& j, TransferNetOptions& o) {
    j.at("feature_dim").get_to(o.feature_dim);
    j.at("hip_channels").get_to(o.hip_channels);
    j.at("style_dim").get_to(o.style_dim);
    j.at("code_channels").get_to(o.code_channels);
    j.at("model_dim").get_to(o.model_dim);
    j.at("heads").get_to(o.heads);
    j.at("layers").get_to(o.layers);
    j.at("feedforward").get_to(o.feedforward);
    j.at("latent_tokens").get_to(o.latent_tokens);
    j.at("latent_dim").get_to(o.latent_dim);
    j.at("max_frames").get_to(o.max_frames);
    j.at("dropout").get_to(o.dropout);
    o.style_to_output = j.value("style_to_output", false);  // Absent in files made before it.
    o.trajectory_smoothing = j.value("trajectory_smoothing", int64_t{0});  // Likewise.
  });
}

Result<ContactNetOptions> contact_net_options_from_json(const std::string& text) {
  return parse_options<ContactNetOptions>(text, "contact net", [](const nlohmann::json& j, ContactNetOptions& o) {
    j.at("hip_channels").get_to(o.hip_channels);
    j.at("hidden").get_to(o.hidden);
    j.at("kernel").get_to(o.kernel);
    j.at("dilations").get_to(o.dilations);
  });
}

Result<ManifoldOptions> manifold_options_from_json(const std::string& text) {
  return parse_options<ManifoldOptions>(text, "manifold", [](const nlohmann::json& j, ManifoldOptions& o) {
    j.at("feature_dim").get_to(o.feature_dim);
    j.at("hip_channels").get_to(o.hip_channels);
    j.at("model_dim").get_to(o.model_dim);
    j.at("heads").get_to(o.heads);
    j.at("encoder_layers").get_to(o.encoder_layers);
    j.at("decoder_layers").get_to(o.decoder_layers);
    j.at("feedforward").get_to(o.feedforward);
    j.at("latent_tokens").get_to(o.latent_tokens);
    j.at("latent_dim").get_to(o.latent_dim);
    j.at("max_frames").get_to(o.max_frames);
    j.at("dropout").get_to(o.dropout);
  });
}

Result<StyleClassifierOptions> style_classifier_options_from_json(const std::string& text) {
  return parse_options<StyleClassifierOptions>(text, "style classifier", [](const nlohmann::json& j, StyleClassifierOptions& o) {
    j.at("feature_dim").get_to(o.feature_dim);
    j.at("styles").get_to(o.styles);
    j.at("hidden").get_to(o.hidden);
    j.at("dropout").get_to(o.dropout);
  });
}

}  // namespace motionstyle::nn
