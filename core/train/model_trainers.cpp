#include "core/train/model_trainers.h"

#include <nlohmann/json.hpp>

#include "core/nn/model_options.h"

namespace motionstyle {
namespace {

std::vector<torch::Tensor> all_parameters(torch::nn::Module& m) { return m.parameters(); }

class ContactNetTrainer : public ModelTrainer {
 public:
  explicit ContactNetTrainer(const nn::ContactNetOptions& o) : net_(o) {}
  std::string tag() const override { return "contact_net"; }
  std::string hyper_parameters() const override { return nn::to_json(net_->options()); }
  torch::nn::Module& module() override { return *net_; }
  std::vector<torch::Tensor> parameters() override { return all_parameters(*net_); }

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

 private:
  nn::ContactNet net_;
};

class ManifoldTrainer : public ModelTrainer {
 public:
  ManifoldTrainer(const nn::ManifoldOptions& o, double beta) : net_(o), beta_(beta) {}
  std::string tag() const override { return "manifold"; }
  std::string hyper_parameters() const override {
    auto j = nlohmann::json::parse(nn::to_json(net_->options()));
    j["beta"] = beta_;
    return j.dump();
  }
  torch::nn::Module& module() override { return *net_; }
  std::vector<torch::Tensor> parameters() override { return all_parameters(*net_); }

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
    const torch::Tensor total = rec + beta * kl;
    return {total, {{"rec_l1", rec.item<double>()}, {"kl", kl.item<double>()}}};
  }

  std::string evaluate(const TrainingSet& data) override {
    double posterior_error = 0, prior_error = 0, windows = 0;
    for (const WindowBatch& b : data.sequential(Split::kValidation, 64)) {
      const nn::LatentDistribution posterior = net_->encode(b.features, b.hip);
      posterior_error += torch::l1_loss(net_->decode(b.hip, posterior.mean), b.features).item<double>() * b.hip.size(0);
      prior_error += torch::l1_loss(net_->decode(b.hip, torch::randn_like(posterior.mean)), b.features).item<double>() * b.hip.size(0);
      windows += b.hip.size(0);
    }
    return nlohmann::json{{"reconstruction_l1", posterior_error / std::max(1.0, windows)},
                          {"prior_sample_l1", prior_error / std::max(1.0, windows)},
                          {"windows", windows}}
        .dump();
  }

 private:
  nn::Manifold net_;
  double beta_;
};

class StyleClassifierTrainer : public ModelTrainer {
 public:
  explicit StyleClassifierTrainer(const nn::StyleClassifierOptions& o) : net_(o) {}
  std::string tag() const override { return "style_classifier"; }
  std::string hyper_parameters() const override { return nn::to_json(net_->options()); }
  torch::nn::Module& module() override { return *net_; }
  std::vector<torch::Tensor> parameters() override { return all_parameters(*net_); }

  std::pair<torch::Tensor, Losses> loss(const TrainingSet& data, std::mt19937& rng, int batch,
                                        double) override {
    WindowBatch b = data.sample(rng, batch, Split::kTrain, 0.5);
    const torch::Tensor logits = net_->forward(b.features);
    const torch::Tensor loss = torch::cross_entropy_loss(logits, b.styles);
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
  nn::StyleClassifier net_;
};

}  // namespace

std::unique_ptr<ModelTrainer> make_contact_net_trainer(const nn::ContactNetOptions& options) {
  return std::make_unique<ContactNetTrainer>(options);
}
std::unique_ptr<ModelTrainer> make_manifold_trainer(const nn::ManifoldOptions& options, double beta) {
  return std::make_unique<ManifoldTrainer>(options, beta);
}
std::unique_ptr<ModelTrainer> make_style_classifier_trainer(const nn::StyleClassifierOptions& options) {
  return std::make_unique<StyleClassifierTrainer>(options);
}

}  // namespace motionstyle
