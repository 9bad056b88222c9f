#include "core/train/model_trainers.h"

#include <nlohmann/json.hpp>

#include "core/train/network_trainer.h"

namespace motionstyle {
namespace {

class ContactNetTrainer : public NetworkTrainer<nn::ContactNet> {
 public:
  explicit ContactNetTrainer(const nn::ContactNetOptions& o) : NetworkTrainer("contact_net", nn::ContactNet(o)) {}

  std::pair<torch::Tensor, Losses> loss(const TrainingSet& data, std::mt19937& rng, int batch,
                                        double) override {
    WindowBatch b = data.sample(rng, batch, Split::kTrain, 0.5);
    std::uniform_real_distribution<float> scale(0.5f, 1.5f);
    torch::Tensor factors = torch::empty({batch, 1, 1});
    for (int i = 0; i < batch; ++i) factors[i] = scale(rng);
    const torch::Tensor logits = net_->forward(b.hip * factors);
    const torch::Tensor loss = torch::binary_cross_entropy_with_logits(logits, b.contacts);
    const double accuracy = ((logits > 0).to(torch::kFloat) == b.contacts).to(torch::kFloat).mean().item<double>();
    return {loss, {{"bce", loss.item<double>()}, {"accuracy", accuracy}}};
  }

  std::string evaluate(const TrainingSet& data) override {
    nlohmann::json metrics;
    const auto batches = data.sequential(Split::kValidation, 64);
    for (double scale : {1.0, 0.5, 1.5}) {
      double correct = 0, total = 0;
      for (const WindowBatch& b : batches) {
        const torch::Tensor predicted = (net_->forward(b.hip * scale) > 0).to(torch::kFloat);
        correct += (predicted == b.contacts).to(torch::kFloat).sum().item<double>();
        total += b.contacts.numel();
      }
      metrics["accuracy_scale_" + std::to_string(scale).substr(0, 3)] = correct / std::max(1.0, total);
    }
    return metrics.dump();
  }

};

class ManifoldTrainer : public NetworkTrainer<nn::Manifold> {
 public:
  ManifoldTrainer(const nn::ManifoldOptions& o, double beta, double spread_weight)
      : NetworkTrainer("manifold", nn::Manifold(o)), beta_(beta), spread_weight_(spread_weight) {}
  std::string hyper_parameters() const override {
    auto j = nlohmann::json::parse(nn::to_json(net_->options()));
    j["beta"] = beta_;
    j["spread_weight"] = spread_weight_;
    return j.dump();
  }

  std::pair<torch::Tensor, Losses> loss(const TrainingSet& data, std::mt19937& rng, int batch,
                                        double progress) override {
    WindowBatch b = data.sample(rng, batch, Split::kTrain, 0.5);
    const nn::LatentDistribution posterior = net_->encode(b.features, b.hip);
    const torch::Tensor z =
        posterior.mean + torch::randn_like(posterior.mean) * (0.5 * posterior.log_var).exp();
    const torch::Tensor reconstruction = net_->decode(b.hip, z);
    const torch::Tensor rec = torch::l1_loss(reconstruction, b.features);
    const torch::Tensor kl = nn::kl_divergence(posterior);
    const double beta = beta_ * std::min(1.0, progress / 0.1);
    const torch::Tensor spread = spread_error(reconstruction, b.features);
    torch::Tensor total = rec + beta * kl;
    if (spread_weight_ > 0) total = total + spread_weight_ * spread;
    return {total, {{"rec_l1", rec.item<double>()}, {"kl", kl.item<double>()}, {"spread_l1", spread.item<double>()}}};
  }

  std::string evaluate(const TrainingSet& data) override {
    double posterior_error = 0, prior_error = 0, windows = 0, decoded_spread = 0, real_spread = 0;
    for (const WindowBatch& b : data.sequential(Split::kValidation, 64)) {
      const nn::LatentDistribution posterior = net_->encode(b.features, b.hip);
      const torch::Tensor decoded = net_->decode(b.hip, posterior.mean);
      posterior_error += torch::l1_loss(decoded, b.features).item<double>() * b.hip.size(0);
      decoded_spread += decoded.std(1, /*unbiased=*/false).mean().item<double>() * b.hip.size(0);
      real_spread += b.features.std(1, /*unbiased=*/false).mean().item<double>() * b.hip.size(0);
      prior_error += torch::l1_loss(net_->decode(b.hip, torch::randn_like(posterior.mean)), b.features).item<double>() * b.hip.size(0);
      windows += b.hip.size(0);
    }
    return nlohmann::json{{"reconstruction_l1", posterior_error / std::max(1.0, windows)},
                          {"prior_sample_l1", prior_error / std::max(1.0, windows)},
                          // How much of the real motion's range over a window the decoder keeps.
                          {"spread_ratio", decoded_spread / std::max(1e-9, real_spread)},
                          {"windows", windows}}
        .dump();
  }

 private:
  // Per window and feature, |std over time of `decoded` - that of `real`|, averaged.
  static torch::Tensor spread_error(const torch::Tensor& decoded, const torch::Tensor& real) {
    return (decoded.std(1, /*unbiased=*/false) - real.std(1, /*unbiased=*/false)).abs().mean();
  }

  double beta_, spread_weight_;
};

class StyleClassifierTrainer : public NetworkTrainer<nn::StyleClassifier> {
 public:
  StyleClassifierTrainer(const nn::StyleClassifierOptions& o, double mixup)
      : NetworkTrainer("style_classifier", nn::StyleClassifier(o)), mixup_(mixup) {}

  std::string hyper_parameters() const override {
    auto j = nlohmann::json::parse(nn::to_json(net_->options()));
    j["mixup"] = mixup_;
    return j.dump();
  }

  std::pair<torch::Tensor, Losses> loss(const TrainingSet& data, std::mt19937& rng, int batch,
                                        double) override {
    WindowBatch b = data.sample(rng, batch, Split::kTrain, 0.5);
    const int64_t n = b.features.size(0);
    // Per window: 1 for itself alone, else its share in a blend with the next window.
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    std::vector<float> own(static_cast<size_t>(n), 1.0f);
    for (float& w : own) {
      if (uniform(rng) < mixup_) w = uniform(rng);
    }
    const torch::Tensor w = torch::tensor(own);
    const torch::Tensor features = w.view({n, 1, 1}) * b.features + (1 - w.view({n, 1, 1})) * b.features.roll(1, 0);
    const torch::Tensor logits = net_->forward(features);
    const torch::Tensor log_p = torch::log_softmax(logits, 1);
    const torch::Tensor loss = -(w * log_p.gather(1, b.styles.view({n, 1})).squeeze(1) +
                                 (1 - w) * log_p.gather(1, b.styles.roll(1, 0).view({n, 1})).squeeze(1))
                                    .mean();
    const double accuracy = (logits.argmax(1) == b.styles).to(torch::kFloat).mean().item<double>();
    return {loss, {{"cross_entropy", loss.item<double>()}, {"accuracy", accuracy}}};
  }

  std::string evaluate(const TrainingSet& data) override {
    double correct = 0, total = 0;
    for (const WindowBatch& b : data.sequential(Split::kValidation, 64)) {
      correct += (net_->forward(b.features).argmax(1) == b.styles).sum().item<double>();
      total += b.styles.size(0);
    }
    return nlohmann::json{{"accuracy", correct / std::max(1.0, total)}, {"windows", total}}.dump();
  }

 private:
  double mixup_;
};

}  // namespace

std::unique_ptr<ModelTrainer> make_contact_net_trainer(const nn::ContactNetOptions& options) {
  return std::make_unique<ContactNetTrainer>(options);
}
std::unique_ptr<ModelTrainer> make_manifold_trainer(const nn::ManifoldOptions& options, double beta,
                                                    double spread_weight) {
  return std::make_unique<ManifoldTrainer>(options, beta, spread_weight);
}
std::unique_ptr<ModelTrainer> make_style_classifier_trainer(const nn::StyleClassifierOptions& options,
                                                            double mixup) {
  return std::make_unique<StyleClassifierTrainer>(options, mixup);
}

}  // namespace motionstyle
