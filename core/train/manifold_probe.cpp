#include "core/train/manifold_probe.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <random>
#include <sstream>
#include <vector>

#include "core/nn/hip_path.h"
#include "core/train/posture_loss.h"

namespace motionstyle {
namespace {

using nn::kVerticalChannel;
// About one step at 30 fps: slower changes of the ground velocity make the path, faster ones
// are how a stride is paced.
constexpr int64_t kStrideFrames = 15;

// Which parts of the hip velocity the fit may change, on top of a fixed one.
enum class FreeHip { kNone, kBounce, kWithinStride, kAll };

struct Variant {
  const char* name;
  bool target_hip;  // Start from the target's own h instead of the content's.
  FreeHip free;
};

const Variant kVariants[] = {
    {"target's h", true, FreeHip::kNone},
    {"content's h", false, FreeHip::kNone},
    {"content's h, bounce free", false, FreeHip::kBounce},
    {"content's h, within-stride free", false, FreeHip::kWithinStride},
    {"content's h, all free", false, FreeHip::kAll},
};

// The part of `delta` [B, T, 4] that the variant lets through: the vertical channel, or that
// and the ground channels less their moving average over a step, or all of it.
torch::Tensor allowed(const torch::Tensor& delta, FreeHip free) {
  if (free == FreeHip::kAll) return delta;
  const torch::Tensor vertical_mask = torch::zeros({1, 1, delta.size(2)});
  vertical_mask[0][0][kVerticalChannel] = 1.0;
  if (free == FreeHip::kBounce) return delta * vertical_mask;
  const torch::Tensor smooth =
      torch::avg_pool1d(delta.transpose(1, 2), {kStrideFrames}, {1}, {kStrideFrames / 2},
                        /*ceil_mode=*/false, /*count_include_pad=*/false)
          .transpose(1, 2);
  return delta * vertical_mask + (delta - smooth) * (1 - vertical_mask);
}

// Per pair [B]: the mean absolute difference of the statistics, in cm.
torch::Tensor posture_error_cm(const torch::Tensor& statistics, const torch::Tensor& target) {
  return (statistics - target).abs().mean({1, 2, 3});
}

// Per pair [B]: the spread statistics averaged over joints and axes, in cm.
torch::Tensor spread_cm(const torch::Tensor& statistics) { return statistics.select(1, 1).mean({1, 2}); }

// Per pair [B]: the root mean square of a latent [B, K, L]. Against the encoder's latents of
// real windows it says whether a fitted latent is one of the manifold's own or lies off it.
torch::Tensor latent_rms(const torch::Tensor& latent) { return latent.pow(2).mean({1, 2}).sqrt(); }

struct Sums {
  double pairs = 0, before = 0, after = 0, spread = 0, target_spread = 0, latent = 0;

  // A row without fitting (its error before and after alike): the pairs where `used` [B] is 1.
  void add_unfitted(const torch::Tensor& statistics, const torch::Tensor& target_statistics,
                    const torch::Tensor& latent_of_row, const torch::Tensor& used) {
    pairs += used.sum().item<double>();
    before += (posture_error_cm(statistics, target_statistics) * used).sum().item<double>();
    after = before;
    spread += (spread_cm(statistics) * used).sum().item<double>();
    target_spread += (spread_cm(target_statistics) * used).sum().item<double>();
    latent += (latent_rms(latent_of_row) * used).sum().item<double>();
  }
};

}  // namespace

std::string probe_manifold_posture(const nn::ModelBundle& models, const TrainingSet& data,
                                   const ManifoldProbeOptions& options) {
  const PostureMeasure measure(data.feature_stats());
  nn::Manifold manifold = models.manifold();
  manifold->eval();
  for (auto& p : manifold->parameters()) p.set_requires_grad(false);
  const size_t styles = models.styles().size();
  constexpr size_t kVariantCount = sizeof(kVariants) / sizeof(kVariants[0]);
  std::vector<std::vector<Sums>> sums(kVariantCount, std::vector<Sums>(styles));
  std::vector<Sums> real(styles);  // Another real window of the pair: the floor.
  std::vector<Sums> network(styles);  // The TransferNet's output, styled by a clip of the target style.
  std::vector<Sums> network_on_target(styles);  // ... styled by the target window.
  // The manifold encoder's latent of the target window, decoded on the content's h: whether
  // that latent would make a training target for the network's (it carries less of the
  // posture than the network already reaches: the encoder leaves to h what h explains).
  std::vector<Sums> target_latent(styles);
  nn::TransferNet transfer = models.transfer_net();
  if (!transfer.is_empty()) transfer->eval();
  std::uniform_int_distribution<int> any_content(0, static_cast<int>(data.cache().contents.size()) - 1);
  std::mt19937 rng(options.seed);
  const auto batches = data.sequential(Split::kValidation, 32);
  int done = 0;
  const size_t variants = options.variants > 0 ? std::min<size_t>(options.variants, kVariantCount) : kVariantCount;
  const auto probed_style = [&](size_t style) {
    return options.styles.empty() ||
           std::find(options.styles.begin(), options.styles.end(), models.styles()[style]) != options.styles.end();
  };
  size_t seen = 0;
  for (const WindowBatch& content : batches) {
    if (options.max_batches > 0 && done >= options.max_batches) break;
    ++seen;
    bool had_pairs = false;
    const int64_t n = content.hip.size(0);
    for (size_t style = 0; style < styles; ++style) {
      if (!probed_style(style)) continue;
      std::vector<WindowRequest> requests;
      for (int64_t i = 0; i < n; ++i) {
        requests.push_back({static_cast<int>(content.contents[i].item<int64_t>()), static_cast<int>(style), false});
      }
      const auto [target, found_all] = data.sample_matching(rng, requests, Split::kValidation);
      // Pairs whose target exists and differs in style from the content.
      const torch::Tensor keep = (found_all > 0.5).logical_and(content.styles != static_cast<int64_t>(style));
      if (keep.sum().item<int64_t>() == 0) continue;
      had_pairs = true;
      const torch::Tensor index = keep.nonzero().squeeze(1);
      const torch::Tensor content_hip = content.hip.index_select(0, index);
      const torch::Tensor content_features = content.features.index_select(0, index);
      const torch::Tensor target_hip = target.hip.index_select(0, index);
      const torch::Tensor target_statistics = measure.statistics(target.features.index_select(0, index));
      const double pairs = static_cast<double>(index.size(0));
      {
        const auto [other, other_found] = data.sample_matching(rng, requests, Split::kValidation);
        torch::NoGradGuard no_grad;
        const torch::Tensor features = other.features.index_select(0, index);
        const torch::Tensor latent = manifold->encode(features, other.hip.index_select(0, index)).mean;
        real[style].add_unfitted(measure.statistics(features), target_statistics, latent, torch::ones({index.size(0)}));
      }
      if (!transfer.is_empty()) {
        torch::NoGradGuard no_grad;
        const torch::Tensor contact = torch::sigmoid(models.contact_net()->forward(content_hip));
        const auto restyle = [&](const torch::Tensor& style_features, const torch::Tensor& used, Sums& s) {
          const nn::TransferCodes codes{transfer->encode_style(style_features),
                                        transfer->encode_contact_timing(contact, content_hip),
                                        transfer->encode_trajectory(content_hip)};
          const nn::TransferOutput out = transfer->decode(codes, content_hip.size(1));
          s.add_unfitted(measure.statistics(manifold->decode(out.hip, out.latent)), target_statistics, out.latent, used);
        };
        std::vector<WindowRequest> style_requests;
        for (int64_t i = 0; i < index.size(0); ++i) style_requests.push_back({any_content(rng), static_cast<int>(style), false});
        const auto [style_clip, style_found] = data.sample_matching(rng, style_requests, Split::kValidation);
        restyle(style_clip.features, style_found, network[style]);
        // Styled by the target window itself: what the network makes of a style clip that
        // shows this very content, against what it makes of one of another content.
        restyle(target.features.index_select(0, index), torch::ones({index.size(0)}), network_on_target[style]);
      }
      {
        torch::NoGradGuard no_grad;
        const torch::Tensor latent = manifold->encode(target.features.index_select(0, index), target_hip).mean;
        target_latent[style].add_unfitted(measure.statistics(manifold->decode(content_hip, latent)), target_statistics,
                                          latent, torch::ones({index.size(0)}));
      }
      for (size_t v = 0; v < variants; ++v) {
        const Variant& variant = kVariants[v];
        const torch::Tensor base_hip = variant.target_hip ? target_hip : content_hip;
        torch::Tensor latent;
        {
          torch::NoGradGuard no_grad;
          latent = manifold->encode(content_features, content_hip).mean.clone();
        }
        latent.set_requires_grad(true);
        torch::Tensor delta = torch::zeros_like(base_hip).set_requires_grad(true);
        const auto hip_of = [&] { return base_hip + allowed(delta, variant.free); };
        std::vector<torch::Tensor> parameters;
        parameters.push_back(latent);
        if (variant.free != FreeHip::kNone) parameters.push_back(delta);
        torch::optim::Adam adam(parameters, torch::optim::AdamOptions(options.rate));
        double before = 0;
        for (int step = 0; step <= options.steps; ++step) {
          const torch::Tensor statistics = measure.statistics(manifold->decode(hip_of(), latent));
          const torch::Tensor error = posture_error_cm(statistics, target_statistics);
          if (step == 0) before = error.sum().item<double>();
          if (step == options.steps) {
            Sums& s = sums[v][style];
            s.pairs += pairs;
            s.before += before;
            s.after += error.sum().item<double>();
            s.spread += spread_cm(statistics).sum().item<double>();
            s.target_spread += spread_cm(target_statistics).sum().item<double>();
            s.latent += latent_rms(latent.detach()).sum().item<double>();
            break;
          }
          adam.zero_grad();
          error.mean().backward();
          adam.step();
        }
      }
    }
    done += had_pairs;
    std::fprintf(stderr, "\r  probed %d batches with pairs, %zu/%zu seen   ", done, seen, batches.size());
  }
  std::fprintf(stderr, "\n");
  std::ostringstream out;
  out << "| hip velocity | target style | pairs | posture error before (cm) | after | spread after / target (cm) | latent RMS |\n"
      << "|---|---|---|---|---|---|---|\n";
  char line[256];
  sums.push_back(target_latent);
  sums.push_back(network);
  sums.push_back(network_on_target);
  sums.push_back(real);
  const char* const unfitted[] = {"content's h, the target's encoded latent (no fit)",
                                  "the transfer network, content's timing and path (no fit)",
                                  "the same, styled by the target window itself (no fit)",
                                  "another real window (no fit)"};
  for (size_t v = 0; v < sums.size(); ++v) {
    const char* name = v < kVariantCount ? kVariants[v].name : unfitted[v - kVariantCount];
    Sums all;
    for (size_t style = 0; style < styles; ++style) {
      const Sums& s = sums[v][style];
      if (s.pairs == 0) continue;
      std::snprintf(line, sizeof(line), "| %s | %s | %.0f | %.2f | %.2f | %.2f / %.2f | %.2f |\n", name,
                    models.styles()[style].c_str(), s.pairs, s.before / s.pairs, s.after / s.pairs,
                    s.spread / s.pairs, s.target_spread / s.pairs, s.latent / s.pairs);
      out << line;
      all.pairs += s.pairs;
      all.before += s.before;
      all.after += s.after;
      all.spread += s.spread;
      all.target_spread += s.target_spread;
      all.latent += s.latent;
    }
    if (all.pairs == 0) continue;
    std::snprintf(line, sizeof(line), "| %s | all | %.0f | %.2f | %.2f | %.2f / %.2f | %.2f |\n", name,
                  all.pairs, all.before / all.pairs, all.after / all.pairs, all.spread / all.pairs,
                  all.target_spread / all.pairs, all.latent / all.pairs);
    out << line;
  }
  return out.str();
}

}  // namespace motionstyle
