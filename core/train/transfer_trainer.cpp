#include "core/train/transfer_trainer.h"

#include <algorithm>
#include <cstdio>
#include <optional>

#include <nlohmann/json.hpp>

#include "core/nn/hip_path.h"
#include "core/nn/model_options.h"
#include "core/stylize/path_correction.h"
#include "core/train/network_trainer.h"
#include "core/train/foot_contact_loss.h"
#include "core/train/posture_loss.h"
#include "core/train/slow_part.h"
#include "core/train/stride_speed_loss.h"

namespace motionstyle {
namespace {

using nn::kVerticalChannel;

// A motion as the transfer network sees it: normalised features and hip velocity.
struct Motion {
  torch::Tensor features;  // [B, T, F]
  torch::Tensor hip;       // [B, T, 4]
  torch::Tensor latent;    // [B, K, L] the manifold latent it was decoded from (generated motions only).
};

class TransferNetTrainer : public NetworkTrainer<nn::TransferNet> {
 public:
  TransferNetTrainer(const nn::TransferNetOptions& o, std::shared_ptr<const nn::ModelBundle> frozen,
                     const TransferLossWeights& weights)
      : NetworkTrainer("transfer_net", nn::TransferNet(o)), frozen_(std::move(frozen)), weights_(weights) {
    for (auto& p : frozen_->manifold()->parameters()) p.set_requires_grad(false);
    for (auto& p : frozen_->contact_net()->parameters()) p.set_requires_grad(false);
    for (auto& p : frozen_->style_classifier()->parameters()) p.set_requires_grad(false);
    const auto& scale = frozen_->hip_scale();
    hip_scale_ = torch::tensor(std::vector<float>(scale.begin(), scale.end())).view({1, 1, 4});
  }

  std::string hyper_parameters() const override {
    auto j = nlohmann::json::parse(nn::to_json(net_->options()));
    j["style_weight"] = weights_.style;
    j["classifier_weight"] = weights_.classifier;
    j["mix_weight"] = weights_.mix;
    j["mix_posture_weight"] = weights_.mix_posture;
    j["posture_weight"] = weights_.posture;
    j["posture_gaussian"] = weights_.posture_gaussian;
    j["posture_spread"] = weights_.posture_spread;
    j["bounce_from_style"] = weights_.bounce_from_style;
    j["sway_from_style"] = weights_.sway_from_style;
    j["timing_bounce_weight"] = weights_.timing_bounce;
    j["timing_bounce_moving_only"] = weights_.timing_bounce_moving_only;
    j["timing_sway_weight"] = weights_.timing_sway;
    j["timing_owns_rhythm"] = weights_.timing_owns_rhythm;
    j["stride_speed_weight"] = weights_.stride_speed;
    j["foot_weight"] = weights_.foot;
    j["timing_weight"] = weights_.timing;
    j["timing_cross_entropy"] = weights_.timing_cross_entropy;
    j["paired_style"] = weights_.paired_style;
    return j.dump();
  }

  std::pair<torch::Tensor, Losses> loss(const TrainingSet& data, std::mt19937& rng, int batch,
                                        double) override {
    const WindowBatch content_batch = data.sample(rng, batch, Split::kTrain, 0.5);
    const WindowBatch style_batch = weights_.paired_style > 0
                                        ? data.sample_styles_for(rng, content_batch, weights_.paired_style, 0.5)
                                        : data.sample(rng, batch, Split::kTrain, 0.5);
    const Motion c{content_batch.features, content_batch.hip, {}};
    const Motion s{style_batch.features, style_batch.hip, {}};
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
    if (!timing_from_style) tj = tj + hip_hold_error(out.hip, c.hip);
    // Contact timing through the frozen f_delta.
    const torch::Tensor ctt = weights_.timing_cross_entropy
        ? torch::binary_cross_entropy_with_logits(frozen_->contact_net()->forward(out.hip),
                                                  (contact_probability(timing_source.hip) > 0.5).to(torch::kFloat))
        : (contact_probability(out.hip) - contact_probability(timing_source.hip)).pow(2).mean();
    torch::Tensor total = rec + 0.5 * cyc + 0.5 * tj + weights_.timing * ctt;
    Losses losses{{"rec", rec.item<double>()}, {"cyc", cyc.item<double>()}, {"tj", tj.item<double>()},
                  {"ctt", ctt.item<double>()}};
    if (timing_from_style) {
      // Logged on these steps only, even at weight 0, so runs can be compared.
      const torch::Tensor bounce_per_pair = (out.hip.select(2, kVerticalChannel) - s.hip.select(2, kVerticalChannel)).pow(2).mean(1);
      const torch::Tensor bounce_pairs = weights_.timing_bounce_moving_only
                                             ? pairs_that_both_move(s.hip * hip_scale_, c.hip * hip_scale_)
                                             : torch::ones_like(bounce_per_pair);
      const torch::Tensor bounce = (bounce_per_pair * bounce_pairs).sum() / bounce_pairs.sum().clamp_min(1.0);
      if (weights_.timing_bounce > 0) total = total + weights_.timing_bounce * bounce;
      losses.emplace_back("timing_bounce", bounce.item<double>());
      const torch::Tensor sway_per_pair = ((fast_part(out.hip) - fast_part(s.hip)).pow(2) * sway_channels_).sum(2).mean(1) / 2;
      const torch::Tensor sway = (sway_per_pair * bounce_pairs).sum() / bounce_pairs.sum().clamp_min(1.0);
      if (weights_.timing_sway > 0) total = total + weights_.timing_sway * sway;
      losses.emplace_back("timing_sway", sway.item<double>());
      const torch::Tensor stride = stride_speed_loss(out.hip * hip_scale_, s.hip * hip_scale_, c.hip * hip_scale_);
      if (weights_.stride_speed > 0) total = total + weights_.stride_speed * stride;
      losses.emplace_back("stride_speed", stride.item<double>());
    }
    {
      // The real performance of the content in the style clip's style; its mirroring follows
      // the content's (a mirrored left-hand wave is a right-hand one). Logged even at weight 0.
      const auto [target, found] = data.sample_matching(rng, pair_requests(content_batch, style_batch), Split::kTrain);
      const PostureMeasure& measure = posture_measure(data);
      // Posture is the latent's to carry: decoded from a fixed H, this loss cannot buy posture
      // by changing the hip velocity (the manifold poses a run from running speed), which would
      // fight the path and timing losses; measured at 150 steps, H's error grew 35% without this.
      const torch::Tensor posed_hip =
          weights_.timing_owns_rhythm && timing_from_style ? out.hip.detach() : posture_hip(out.hip);
      const torch::Tensor posed = frozen_->manifold()->decode(posed_hip, out.latent);
      const torch::Tensor posed_statistics = measure.statistics(posed);
      const torch::Tensor target_statistics = measure.statistics(target.features).detach();
      const torch::Tensor posture =
          weights_.posture_gaussian
              ? gaussian_posture_loss(posed_statistics, target_statistics, found, posture_units(data))
              : posture_loss(posed_statistics, target_statistics, found, weights_.posture_spread);
      if (weights_.posture > 0) total = total + weights_.posture * posture;
      losses.emplace_back("posture", posture.item<double>());
      const torch::Tensor foot = planted_foot_loss(foot_speed(data).speeds(posed), contact_probability(out.hip));
      if (weights_.foot > 0) total = total + weights_.foot * foot;
      losses.emplace_back("foot", foot.item<double>());
      if (weights_.classifier > 0) {
        const torch::Tensor logits = frozen_->style_classifier()->forward(posed);
        const torch::Tensor classified = torch::cross_entropy_loss(logits, style_batch.styles);
        total = total + weights_.classifier * classified;
        losses.emplace_back("classifier", classified.item<double>());
      }
    }
    if (weights_.mix > 0) {
      const torch::Tensor mixed = mix_loss(rng, c, s, style_batch.styles);
      total = total + weights_.mix * mixed;
      losses.emplace_back("mix", mixed.item<double>());
    }
    if (weights_.mix_posture > 0) {
      const torch::Tensor mixed = mix_posture_loss(data, rng, content_batch, style_batch);
      total = total + weights_.mix_posture * mixed;
      losses.emplace_back("mix_posture", mixed.item<double>());
    }
    if (weights_.style > 0) {
      // L_style (Eq. 4): Gram matrices of the manifold encoder's latent of the output and of s.
      const torch::Tensor style = (gram(frozen_->manifold()->encode(out.features, out.hip).mean) -
                                   gram(frozen_->manifold()->encode(s.features, s.hip).mean))
                                      .pow(2)
                                      .mean();
      total = total + weights_.style * style;
      losses.emplace_back("style", style.item<double>());
    }
    losses.insert(losses.begin(), {"total", total.item<double>()});
    return {total, losses};
  }
  std::string evaluate(const TrainingSet& data) override {
    // Validation pairs: each window as content, restyled by the window `half` places on.
    const auto batches = data.sequential(Split::kValidation, 32);
    double style_hits = 0, pairs = 0, rec = 0, tj = 0;
    // Posture against a real validation window of the content in the target style, for the
    // output, for the content itself (what leaving it unchanged scores) and for another real
    // window of that pair (the floor: windows of one pair differ too).
    std::mt19937 rng(7);
    double posture_out = 0, posture_content = 0, posture_real = 0, posture_pairs = 0;
    double gaussian_out = 0, gaussian_content = 0;  // gaussian_posture_loss of the same.
    const PostureMeasure& measure = posture_measure(data);
    const torch::Tensor units = posture_units(data);
    for (size_t k = 0; k < batches.size(); ++k) {
      const WindowBatch& cb = batches[k];
      const WindowBatch& sb = batches[(k + batches.size() / 2) % batches.size()];
      const int64_t n = std::min(cb.hip.size(0), sb.hip.size(0));
      const Motion c{cb.features.slice(0, 0, n), cb.hip.slice(0, 0, n), {}};
      const Motion s{sb.features.slice(0, 0, n), sb.hip.slice(0, 0, n), {}};
      const Motion out = generate(s, c, c);
      style_hits += (frozen_->style_classifier()->forward(out.features).argmax(1) == sb.styles.slice(0, 0, n))
                        .sum().item<double>();
      rec += (generate(c, c, c).features - c.features).abs().mean().item<double>() * n;
      tj += (out.hip - c.hip).pow(2).mean().item<double>() * n;
      pairs += static_cast<double>(n);
      const auto [target, found] = data.sample_matching(rng, pair_requests(cb, sb, n), Split::kValidation);
      const torch::Tensor target_statistics = measure.statistics(target.features);
      const double matched = found.sum().item<double>();
      posture_out += 10.0 * posture_loss(measure.statistics(out.features), target_statistics, found).item<double>() * matched;
      posture_content += 10.0 * posture_loss(measure.statistics(c.features), target_statistics, found).item<double>() * matched;
      gaussian_out += gaussian_posture_loss(measure.statistics(out.features), target_statistics, found, units).item<double>() * matched;
      gaussian_content += gaussian_posture_loss(measure.statistics(c.features), target_statistics, found, units).item<double>() * matched;
      const auto [other, other_found] = data.sample_matching(rng, pair_requests(cb, sb, n), Split::kValidation);
      posture_real += 10.0 * posture_loss(measure.statistics(other.features), target_statistics, found * other_found).item<double>() * matched;
      posture_pairs += matched;
    }
    return nlohmann::json{{"style_accuracy", style_hits / std::max(1.0, pairs)},
                          {"reconstruction_l1", rec / std::max(1.0, pairs)},
                          {"hip_mse", tj / std::max(1.0, pairs)},
                          {"posture_error_cm", posture_out / std::max(1.0, posture_pairs)},
                          {"posture_error_content_cm", posture_content / std::max(1.0, posture_pairs)},
                          {"posture_error_real_cm", posture_real / std::max(1.0, posture_pairs)},
                          {"posture_gaussian", gaussian_out / std::max(1.0, posture_pairs)},
                          {"posture_gaussian_content", gaussian_content / std::max(1.0, posture_pairs)},
                          {"pairs", pairs}}
        .dump();
  }

 private:
  // For each of the first `n` (all if -1) pairs: the content's content and mirroring, the style's style.
  static std::vector<WindowRequest> pair_requests(const WindowBatch& content, const WindowBatch& style,
                                                  int64_t n = -1) {
    if (n < 0) n = content.contents.size(0);
    std::vector<WindowRequest> requests;
    for (int64_t i = 0; i < n; ++i) {
      requests.push_back({static_cast<int>(content.contents[i].item<int64_t>()),
                          static_cast<int>(style.styles[i].item<int64_t>()), content.mirrored[i].item<bool>()});
    }
    return requests;
  }

  const FootSpeed& foot_speed(const TrainingSet& data) {
    if (!foot_speed_) foot_speed_.emplace(data.feature_stats());
    return *foot_speed_;
  }

  // H as the posture loss sees it: detached, but for its vertical channel with bounce_from_style
  // and its sideways and yaw-rate channels with sway_from_style.
  torch::Tensor posture_hip(const torch::Tensor& hip) const {
    if (!weights_.bounce_from_style && !weights_.sway_from_style) return hip.detach();
    torch::Tensor reached = torch::zeros({1, 1, 4});
    if (weights_.bounce_from_style) reached[0][0][kVerticalChannel] = 1.0;
    if (weights_.sway_from_style) reached = reached + sway_channels_;
    return hip.detach() * (1 - reached) + hip * reached;
  }

  // The stride's rhythm in h: what the path correction's split leaves beside the slow part.
  static torch::Tensor fast_part(const torch::Tensor& hip) { return hip - slow_part(hip, kPathCorrectionSigmaFrames); }

  // L_tj's hold of H on the content's h: the squared difference on every channel but the
  // vertical with bounce_from_style; with sway_from_style, on the sideways and yaw-rate
  // channels the difference of their slow parts.
  torch::Tensor hip_hold_error(const torch::Tensor& hip, const torch::Tensor& content) const {
    torch::Tensor error = (hip - content).pow(2);
    if (weights_.sway_from_style) {
      const torch::Tensor slow_error =
          (slow_part(hip, kPathCorrectionSigmaFrames) - slow_part(content, kPathCorrectionSigmaFrames)).pow(2);
      error = error * (1 - sway_channels_) + slow_error * sway_channels_;
    }
    return (weights_.bounce_from_style ? error.index_select(2, ground_channels_) : error).mean();
  }

  const PostureMeasure& posture_measure(const TrainingSet& data) {
    if (!posture_measure_) posture_measure_.emplace(data.feature_stats());
    return *posture_measure_;
  }

  // within_group_spread of 2048 training windows, drawn the same way on every run and resume.
  const torch::Tensor& posture_units(const TrainingSet& data) {
    if (posture_units_.defined()) return posture_units_;
    torch::NoGradGuard no_grad;
    std::mt19937 rng(11);
    std::vector<torch::Tensor> statistics, groups;
    for (int k = 0; k < 64; ++k) {
      const WindowBatch b = data.sample(rng, 32, Split::kTrain, 0.5);
      statistics.push_back(posture_measure(data).statistics(b.features));
      groups.push_back((b.styles * 1000 + b.contents) * 2 + b.mirrored.to(torch::kInt64));
    }
    posture_units_ = within_group_spread(torch::cat(statistics), torch::cat(groups));
    const torch::Tensor means = posture_units_.select(1, 0), spreads = posture_units_.select(1, 1);
    std::printf("posture units (cm): means %.2f-%.2f (median %.2f), spreads %.2f-%.2f (median %.2f)\n",
                means.min().item<float>(), means.max().item<float>(), means.median().item<float>(),
                spreads.min().item<float>(), spreads.max().item<float>(), spreads.median().item<float>());
    return posture_units_;
  }

  // [B, K, L] latent tokens -> [B, L, L] Gram matrix, averaged over the tokens.
  static torch::Tensor gram(const torch::Tensor& latent) {
    return torch::matmul(latent.transpose(1, 2), latent) / static_cast<double>(latent.size(1));
  }

  torch::Tensor contact_probability(const torch::Tensor& hip) {
    return torch::sigmoid(frozen_->contact_net()->forward(hip));
  }

  // G(style, contact timing, trajectory): the motion with those three sources.
  // A mix's weight of its first entry for each of `n` pairs, drawn uniformly: [n, 1].
  static torch::Tensor mix_weights(std::mt19937& rng, int64_t n) {
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    std::vector<float> drawn(static_cast<size_t>(n));
    for (float& w : drawn) w = uniform(rng);
    return torch::tensor(drawn).view({n, 1});
  }

  // The content in a mix of each pair's style clip and the next pair's (weights w and 1 - w per
  // pair, drawn from `rng`), timing and path the content's, decoded as the posture loss decodes;
  // the classifier's cross-entropy against the two labels in the same weights.
  torch::Tensor mix_loss(std::mt19937& rng, const Motion& c, const Motion& s, const torch::Tensor& styles) {
    const int64_t n = s.features.size(0);
    const torch::Tensor w = mix_weights(rng, n);
    const torch::Tensor first = net_->encode_style(s.features);
    nn::TransferCodes codes{w * first + (1 - w) * first.roll(1, 0),
                            net_->encode_contact_timing(contact_probability(c.hip), c.hip),
                            net_->encode_trajectory(c.hip)};
    const nn::TransferOutput out = net_->decode(codes, c.hip.size(1));
    const torch::Tensor posed = frozen_->manifold()->decode(posture_hip(out.hip), out.latent);
    const torch::Tensor log_p = torch::log_softmax(frozen_->style_classifier()->forward(posed), 1);
    const torch::Tensor chosen = log_p.gather(1, styles.view({n, 1}));
    const torch::Tensor other = log_p.gather(1, styles.roll(1, 0).view({n, 1}));
    return -(w * chosen + (1 - w) * other).mean();
  }

  // The content in a mix of `style_batch`'s clips and another draw's (weights w and 1 - w per
  // pair), timing and path the content's, decoded as the posture loss decodes; its posture
  // statistics against the same mixture of those of real performances of the content in the two
  // styles, over the pairs where the data holds both.
  torch::Tensor mix_posture_loss(const TrainingSet& data, std::mt19937& rng, const WindowBatch& content_batch,
                                 const WindowBatch& style_batch) {
    const WindowBatch other_batch = data.sample_styles_for(rng, content_batch, std::max(weights_.paired_style, 0.7), 0.5);
    const int64_t n = style_batch.features.size(0);
    const torch::Tensor w = mix_weights(rng, n);
    const auto [first_target, first_found] = data.sample_matching(rng, pair_requests(content_batch, style_batch), Split::kTrain);
    const auto [other_target, other_found] = data.sample_matching(rng, pair_requests(content_batch, other_batch), Split::kTrain);
    const PostureMeasure& measure = posture_measure(data);
    const torch::Tensor ws = w.view({n, 1, 1, 1});
    const torch::Tensor target = (ws * measure.statistics(first_target.features) +
                                  (1 - ws) * measure.statistics(other_target.features))
                                     .detach();
    nn::TransferCodes codes{w * net_->encode_style(style_batch.features) + (1 - w) * net_->encode_style(other_batch.features),
                            net_->encode_contact_timing(contact_probability(content_batch.hip), content_batch.hip),
                            net_->encode_trajectory(content_batch.hip)};
    const nn::TransferOutput out = net_->decode(codes, content_batch.hip.size(1));
    const torch::Tensor posed = frozen_->manifold()->decode(posture_hip(out.hip), out.latent);
    return posture_loss(measure.statistics(posed), target, first_found * other_found, weights_.posture_spread);
  }

  Motion generate(const Motion& style, const Motion& timing, const Motion& trajectory) {
    nn::TransferCodes codes{net_->encode_style(style.features),
                            net_->encode_contact_timing(contact_probability(timing.hip), timing.hip),
                            net_->encode_trajectory(trajectory.hip)};
    const nn::TransferOutput out = net_->decode(codes, trajectory.hip.size(1));
    return {frozen_->manifold()->decode(out.hip, out.latent), out.hip, out.latent};
  }

  std::shared_ptr<const nn::ModelBundle> frozen_;
  TransferLossWeights weights_;
  std::optional<PostureMeasure> posture_measure_;
  torch::Tensor posture_units_;  // [1, 2, J, 3], built on first use.
  std::optional<FootSpeed> foot_speed_;  // Built on first use, from the data's statistics.
  torch::Tensor hip_scale_;
  const torch::Tensor ground_channels_ = torch::tensor({0, 2, 3}, torch::kInt64);  // x, z, yaw rate.
  const torch::Tensor sway_channels_ = torch::tensor({1.0f, 0.0f, 0.0f, 1.0f}).view({1, 1, 4});  // x, yaw rate.
  int64_t step_ = 0;
};

}  // namespace

std::unique_ptr<ModelTrainer> make_transfer_net_trainer(const nn::TransferNetOptions& options,
                                                        std::shared_ptr<const nn::ModelBundle> frozen,
                                                        const TransferLossWeights& weights) {
  return std::make_unique<TransferNetTrainer>(options, std::move(frozen), weights);
}

}  // namespace motionstyle
