#include "core/train/transfer_trainer.h"

#include <nlohmann/json.hpp>

#include "core/nn/hip_path.h"
#include "core/nn/model_options.h"
#include "core/train/network_trainer.h"

namespace motionstyle {
namespace {

// A motion as the transfer network sees it: normalised features and hip velocity.
struct Motion {
  torch::Tensor features;  // [B, T, F]
  torch::Tensor hip;       // [B, T, 4]
};

class TransferNetTrainer : public NetworkTrainer<nn::TransferNet> {
 public:
  TransferNetTrainer(const nn::TransferNetOptions& o, std::shared_ptr<const nn::ModelBundle> frozen,
                     double style_weight)
      : NetworkTrainer("transfer_net", nn::TransferNet(o)), frozen_(std::move(frozen)), style_weight_(style_weight) {
    for (auto& p : frozen_->manifold()->parameters()) p.set_requires_grad(false);
    for (auto& p : frozen_->contact_net()->parameters()) p.set_requires_grad(false);
    const auto& scale = frozen_->hip_scale();
    hip_scale_ = torch::tensor(std::vector<float>(scale.begin(), scale.end())).view({1, 1, 4});
  }

  std::string hyper_parameters() const override {
    auto j = nlohmann::json::parse(nn::to_json(net_->options()));
    j["style_weight"] = style_weight_;
    return j.dump();
  }

  std::pair<torch::Tensor, Losses> loss(const TrainingSet& data, std::mt19937& rng, int batch,
                                        double) override {
    const WindowBatch content_batch = data.sample(rng, batch, Split::kTrain, 0.5);
    const WindowBatch style_batch = data.sample(rng, batch, Split::kTrain, 0.5);
    const Motion c{content_batch.features, content_batch.hip};
    const Motion s{style_batch.features, style_batch.hip};
    // z_ct comes alternately from the style and the content clip (the paper's §3.3).
    const bool timing_from_style = (step_++ % 2) == 1;
    const Motion& timing_source = timing_from_style ? s : c;

    // out = G(s, timing source, c): style from s, trajectory from c.
    const Motion out = generate(s, timing_source, c);
    const torch::Tensor rec = (generate(c, c, c).features - c.features).abs().mean() +
                              (generate(s, s, s).features - s.features).abs().mean();
    // Cycles back to each input take from `out` only what `out` took from the other clip: its
    // style always, its contact timing only when that was the content's.
    const Motion& back_timing = timing_from_style ? c : out;
    const torch::Tensor cyc = (generate(c, back_timing, out).features - c.features).abs().mean() +
                              (generate(out, s, s).features - s.features).abs().mean();
    // Trajectory: H against the content's h, and their ground paths (in units of 10 cm). H may
    // only be pulled toward h_c as a whole when the timing is the content's too; otherwise the
    // two terms would pull H's timing two ways and the network learns to ignore z_ct.
    const torch::Tensor path_error =
        (nn::project_hip_path(out.hip * hip_scale_) - nn::project_hip_path(c.hip * hip_scale_)) / 10.0;
    torch::Tensor tj = 0.2 * path_error.pow(2).mean();
    if (!timing_from_style) tj = tj + (out.hip - c.hip).pow(2).mean();
    // Contact timing through the frozen f_delta.
    const torch::Tensor ctt = (contact_probability(out.hip) - contact_probability(timing_source.hip)).pow(2).mean();
    torch::Tensor total = rec + 0.5 * cyc + 0.5 * tj + 0.5 * ctt;
    Losses losses{{"rec", rec.item<double>()}, {"cyc", cyc.item<double>()}, {"tj", tj.item<double>()},
                  {"ctt", ctt.item<double>()}};
    if (style_weight_ > 0) {
      // L_style (Eq. 4): Gram matrices of the manifold encoder's latent of the output and of s.
      const torch::Tensor style = (gram(frozen_->manifold()->encode(out.features, out.hip).mean) -
                                   gram(frozen_->manifold()->encode(s.features, s.hip).mean))
                                      .pow(2)
                                      .mean();
      total = total + style_weight_ * style;
      losses.emplace_back("style", style.item<double>());
    }
    losses.insert(losses.begin(), {"total", total.item<double>()});
    return {total, losses};
  }
  std::string evaluate(const TrainingSet& data) override {
    // Validation pairs: each window as content, restyled by the window `half` places on.
    const auto batches = data.sequential(Split::kValidation, 32);
    double style_hits = 0, pairs = 0, rec = 0, tj = 0;
    for (size_t k = 0; k < batches.size(); ++k) {
      const WindowBatch& cb = batches[k];
      const WindowBatch& sb = batches[(k + batches.size() / 2) % batches.size()];
      const int64_t n = std::min(cb.hip.size(0), sb.hip.size(0));
      const Motion c{cb.features.slice(0, 0, n), cb.hip.slice(0, 0, n)};
      const Motion s{sb.features.slice(0, 0, n), sb.hip.slice(0, 0, n)};
      const Motion out = generate(s, c, c);
      style_hits += (frozen_->style_classifier()->forward(out.features).argmax(1) == sb.styles.slice(0, 0, n))
                        .sum().item<double>();
      rec += (generate(c, c, c).features - c.features).abs().mean().item<double>() * n;
      tj += (out.hip - c.hip).pow(2).mean().item<double>() * n;
      pairs += static_cast<double>(n);
    }
    return nlohmann::json{{"style_accuracy", style_hits / std::max(1.0, pairs)},
                          {"reconstruction_l1", rec / std::max(1.0, pairs)},
                          {"hip_mse", tj / std::max(1.0, pairs)},
                          {"pairs", pairs}}
        .dump();
  }

 private:
  // [B, K, L] latent tokens -> [B, L, L] Gram matrix, averaged over the tokens.
  static torch::Tensor gram(const torch::Tensor& latent) {
    return torch::matmul(latent.transpose(1, 2), latent) / static_cast<double>(latent.size(1));
  }

  torch::Tensor contact_probability(const torch::Tensor& hip) {
    return torch::sigmoid(frozen_->contact_net()->forward(hip));
  }

  // G(style, contact timing, trajectory): the motion with those three sources.
  Motion generate(const Motion& style, const Motion& timing, const Motion& trajectory) {
    nn::TransferCodes codes{net_->encode_style(style.features),
                            net_->encode_contact_timing(contact_probability(timing.hip), timing.hip),
                            net_->encode_trajectory(trajectory.hip)};
    const nn::TransferOutput out = net_->decode(codes, trajectory.hip.size(1));
    return {frozen_->manifold()->decode(out.hip, out.latent), out.hip};
  }

  std::shared_ptr<const nn::ModelBundle> frozen_;
  double style_weight_;
  torch::Tensor hip_scale_;
  int64_t step_ = 0;
};

}  // namespace

std::unique_ptr<ModelTrainer> make_transfer_net_trainer(const nn::TransferNetOptions& options,
                                                        std::shared_ptr<const nn::ModelBundle> frozen,
                                                        double style_weight) {
  return std::make_unique<TransferNetTrainer>(options, std::move(frozen), style_weight);
}

}  // namespace motionstyle
