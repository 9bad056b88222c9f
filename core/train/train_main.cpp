// motionstyle-train: builds the training set's feature cache (and, with the models, trains).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/motion/bvh.h"
#include "core/train/feature_cache.h"
#include "core/nn/checkpoint.h"
#include "core/nn/model_bundle.h"
#include "core/nn/allocator.h"
#include "core/nn/threads.h"
#include "core/train/manifold_probe.h"
#include "core/train/style_code_fit.h"
#include "core/train/style_takes.h"
#include "core/train/model_report.h"
#include "core/train/model_trainers.h"
#include "core/train/transfer_trainer.h"

namespace motionstyle {
namespace {

const char* kUsage =
    "usage: motionstyle-train cache --data PATH --out FILE [--threads N] [--without-styles A,B]\n"
    "       motionstyle-train MODEL --cache FILE [--work DIR] [--out DIR] [--steps N]\n"
    "                         [--batch N] [--lr F] [--seed N] [--threads N] [--beta F] [--mixup P]\n"
    "                         [--spread-weight F] [--style-weight F] [--classifier-weight F]\n"
    "                         [--mix-weight F] [--mix-posture-weight F] [--posture-weight F]\n"
    "                         [--posture-gaussian] [--posture-spread-weight F]\n"
    "                         [--bounce-from-style] [--sway-from-style] [--foot-weight F]\n"
    "                         [--timing-bounce-weight F] [--timing-bounce-moving-only]\n"
    "                         [--timing-sway-weight F] [--timing-owns-rhythm]\n"
    "                         [--stride-speed-weight F]\n"
    "                         [--timing-weight F] [--timing-cross-entropy] [--init FILE]\n"
    "                         [--checkpoint-every N] [--log-every N] [--autocast-bf16]\n"
    "                         [--style-to-output] [--trajectory-smoothing N]\n"
    "                         [--stats-from DIR] [--style-balance F] [--paired-style P]\n"
    "  cache: PATH is the unpacked Bandai-Namco folder (holding data/) or a CSV manifest with\n"
    "    the columns path, style, content, or several of them comma-separated (a style name an\n"
    "    earlier one has too becomes NAME-d1 for dataset 1, NAME-MANIFEST else). Writes the\n"
    "    binary feature cache. --without-styles: leave every clip of those styles out (named as\n"
    "    the cache labels them, e.g. sad,active-d1), to judge a model on styles it never saw.\n"
    "  MODEL: contact_net | style_classifier | manifold | transfer_net (last: it needs the\n"
    "    other three in --out, frozen). Trains it on the cache's training\n"
    "    split, resuming from DIR/MODEL.ckpt (default work dir: build/training) if present,\n"
    "    and writes the finished model to --out (default models/default) with its validation\n"
    "    metrics. Losses go to DIR/MODEL_loss.csv. --beta: the manifold's KL weight;\n"
    "    --spread-weight: the manifold's loss on each feature's range over the window, decoded\n"
    "    against real (default 0); --mixup P: the style classifier's share of windows blended\n"
    "    with another (weights w, 1 - w) and scored against both labels, so that a motion between\n"
    "    two styles reads as both (default 0);\n"
    "    --style-weight: the transfer net's L_style weight (default 0, as in the paper);\n"
    "    --classifier-weight: its loss of the frozen style classifier's cross-entropy on the\n"
    "    output against the style clip's style (default 0); --mix-weight: its loss of that\n"
    "    classifier on the output of a mix of two style clips' codes (weights w, 1 - w drawn\n"
    "    per pair) against the two styles in those weights (default 0); --mix-posture-weight: its\n"
    "    posture loss on such a mix against the same mixture of two real performances' posture\n"
    "    (default 0);\n"
    "    --posture-weight: its supervised posture loss against the real clip of the content in\n"
    "    the target style (default 0); --posture-gaussian: that loss is the squared difference of each\n"
    "    posture statistic in units of its spread between performances of one content and style\n"
    "    (a Gaussian log-likelihood), instead of the mean absolute difference in cm;\n"
    "    --posture-spread-weight: in that mean absolute difference, the spreads' differences\n"
    "    count this many times the means' (default 1); --paired-style P: that share of the\n"
    "    pairs takes its style clip from a style the content was taken in, so that the loss has\n"
    "    a target (default 0: style clips drawn like contents);\n"
    "    --bounce-from-style: the hip's vertical velocity is the style's (the posture loss\n"
    "    reaches it; H is held to the content's h on the ground channels only);\n"
    "    --sway-from-style: so are its sideways and yaw-rate velocity's fast parts (the posture\n"
    "    loss reaches them; H is held to the content's h there by the slow part only);\n"
    "    --timing-bounce-weight: on steps whose contact timing is the style clip's, H's vertical\n"
    "    channel held to that clip's h (default 0); --timing-bounce-moving-only: that only where\n"
    "    the content and the style clip both move; --timing-sway-weight: on those steps, the\n"
    "    fast part of H's sideways and yaw-rate channels held to that clip's, on the same pairs\n"
    "    (default 0); --timing-owns-rhythm: on those steps the posture loss does not reach H;\n"
    "    --stride-speed-weight: on those steps, the\n"
    "    ground speed over its window mean held to the style clip's (default 0);\n"
    "    --foot-weight: its planted-foot loss, feet still where\n"
    "    f_delta(H) says they touch (default 0); --timing-weight: L_ctt's\n"
    "    weight, f_delta(H) against the timing source's contacts (default 0.5, the paper's);\n"
    "    --timing-cross-entropy: L_ctt as cross-entropy of f_delta(H)'s logits against those\n"
    "    contacts thresholded, not the squared difference of probabilities. --init: a model\n"
    "    file to start from (fine-tuning) when there is no checkpoint to resume; steps count\n"
    "    from 0. --checkpoint-every: steps between checkpoints with optimiser state (default\n"
    "    500). --autocast-bf16: run the\n"
    "    forward passes under CPU autocast to bfloat16 (measure first; fp32 is the default).\n"
    "    --style-to-output: the transfer net's style also scales and shifts its transformer's\n"
    "    output and offsets its latent (new layers, zero at first: --init from a model without\n"
    "    them starts where that model was). --trajectory-smoothing N: its trajectory encoder\n"
    "    reads h averaged over N frames (odd), the path without the stride's steps (default 0).\n"
    "    --stats-from DIR: normalise by the statistics of DIR/manifold.ckpt instead of the\n"
    "    cache's own, so that models trained on other data (--init, the frozen ones) see these\n"
    "    windows as they were taught to: a fine-tune on wider data. --style-balance F: draw\n"
    "    training windows with each style's share as its window count to the power 1 - F (0:\n"
    "    every window alike, the default; 1: every style alike), so that a capture set of few\n"
    "    clips is seen.\n"
    "  report --models DIR --cache FILE [--samples N]: the model card's figures on the\n"
    "    validation split, as JSON.\n"
    "  probe --models DIR --cache FILE [--batches N] [--steps N] [--styles A,B] [--variants N]:\n"
    "    how much of each style's posture the manifold can carry on another clip's hip velocity\n"
    "    (the latent fitted to a real window of the content in the target style), as a markdown\n"
    "    table. --batches: stop after N batches of 32 windows that had pairs; --styles: only\n"
    "    these target styles; --variants N: only the first N hip-velocity variants (1: the\n"
    "    target's own h, 2: and the content's).\n"
    "  style_code --models DIR --cache FILE --styles A,B --out DIR [--steps N] [--rate F] [--threads N]:\n"
    "    for styles the models never learnt, the transfer network's style code fitted (the\n"
    "    networks frozen) so that the network performs the cache's training contents as each\n"
    "    style's real takes do; writes OUT/NAME.code.json, which the engine reads beside the\n"
    "    style clip OUT/NAME.bvh. The cache may hold more data than the models were trained on:\n"
    "    it is normalised by the models' statistics.\n"
    "  style_takes --data DIRS --styles A,B --out DIR [--seconds F] [--min-seconds F] [--decimals N]:\n"
    "    each style's training-split takes, one per content, cut to their middle F seconds\n"
    "    (default 3; shorter than --min-seconds, default 1.5, left out) with N decimals (default\n"
    "    2), as OUT/STYLE/CONTENT.bvh: the takes of a style by example that\n"
    "    the engine fits each answer toward (the one of the content's motion); the take already\n"
    "    bundled as OUT/STYLE.bvh (same frames) is left out.\n";

int run_cache(const std::vector<std::string>& args) {
  std::string data, out;
  std::vector<std::string> left_out;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--data" && i + 1 < args.size()) data = args[++i];
    else if (args[i] == "--out" && i + 1 < args.size()) out = args[++i];
    else if (args[i] == "--without-styles" && i + 1 < args.size()) {
      std::stringstream list(args[++i]);
      for (std::string name; std::getline(list, name, ',');) left_out.push_back(name);
    }
    else if (args[i] == "--threads" && i + 1 < args.size()) threads = std::stoi(args[++i]);
    else {
      std::cerr << "motionstyle-train cache: unexpected argument '" << args[i] << "'\n" << kUsage;
      return 2;
    }
  }
  if (data.empty() || out.empty()) {
    std::cerr << kUsage;
    return 2;
  }
  auto index = index_dataset(data);
  if (index.ok() && !left_out.empty()) index = without_styles(std::move(index).value(), left_out);
  if (!index.ok()) {
    std::cerr << "motionstyle-train: " << index.message() << "\n";
    return 1;
  }
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto cache = build_feature_cache(index.value(), threads, [&](int done, int total) {
    if (done % 100 == 0 || done == total) {
      const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
      std::fprintf(stderr, "\r  analysed %d/%d clips, %.0f s elapsed, ETA %.0f s   ", done, total,
                   elapsed, elapsed / done * (total - done));
    }
  });
  std::fprintf(stderr, "\n");
  if (!cache.ok()) {
    std::cerr << "motionstyle-train: " << cache.message() << "\n";
    return 1;
  }
  const double build_s = std::chrono::duration<double>(Clock::now() - start).count();
  if (Status s = save_feature_cache(cache.value(), out); !s.ok()) {
    std::cerr << "motionstyle-train: " << s.message() << "\n";
    return 1;
  }
  const auto load_start = Clock::now();
  auto loaded = load_feature_cache(out);
  const double load_s = std::chrono::duration<double>(Clock::now() - load_start).count();
  if (!loaded.ok()) {
    std::cerr << "motionstyle-train: " << loaded.message() << "\n";
    return 1;
  }
  int validation = 0;
  for (const CachedClip& clip : loaded.value().clips) validation += clip.split == Split::kValidation;
  std::printf("wrote %s: %zu clips (%d validation), %ld frames, data hash %s\n", out.c_str(),
              loaded.value().clips.size(), validation, loaded.value().total_frames(),
              loaded.value().data_hash.c_str());
  std::printf("built in %.1f s on %d threads; loads in %.2f s\n", build_s, threads, load_s);
  return 0;
}

int run_model(const std::string& model, const std::vector<std::string>& args) {
  std::string cache_path, stats_from;
  double style_balance = 0;
  TrainerOptions options;
  options.work_dir = "build/training";
  options.out_dir = "models/default";
  int threads = 2;
  double beta = 1e-3, spread_weight = 0.0, mixup = 0.0;
  TransferLossWeights transfer_weights;
  nn::TransferNetOptions transfer_options;
  bool steps_given = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool has_value = i + 1 < args.size();
    if (a == "--cache" && has_value) cache_path = args[++i];
    else if (a == "--work" && has_value) options.work_dir = args[++i];
    else if (a == "--out" && has_value) options.out_dir = args[++i];
    else if (a == "--steps" && has_value) { options.steps = std::stoll(args[++i]); steps_given = true; }
    else if (a == "--batch" && has_value) options.batch = std::stoi(args[++i]);
    else if (a == "--lr" && has_value) options.learning_rate = std::stod(args[++i]);
    else if (a == "--seed" && has_value) options.seed = std::stoull(args[++i]);
    else if (a == "--threads" && has_value) threads = std::stoi(args[++i]);
    else if (a == "--beta" && has_value) beta = std::stod(args[++i]);
    else if (a == "--spread-weight" && has_value) spread_weight = std::stod(args[++i]);
    else if (a == "--mixup" && has_value) mixup = std::stod(args[++i]);
    else if (a == "--style-weight" && has_value) transfer_weights.style = std::stod(args[++i]);
    else if (a == "--classifier-weight" && has_value) transfer_weights.classifier = std::stod(args[++i]);
    else if (a == "--mix-weight" && has_value) transfer_weights.mix = std::stod(args[++i]);
    else if (a == "--mix-posture-weight" && has_value) transfer_weights.mix_posture = std::stod(args[++i]);
    else if (a == "--posture-weight" && has_value) transfer_weights.posture = std::stod(args[++i]);
    else if (a == "--paired-style" && has_value) transfer_weights.paired_style = std::stod(args[++i]);
    else if (a == "--posture-gaussian") transfer_weights.posture_gaussian = true;
    else if (a == "--posture-spread-weight" && has_value) transfer_weights.posture_spread = std::stod(args[++i]);
    else if (a == "--bounce-from-style") transfer_weights.bounce_from_style = true;
    else if (a == "--sway-from-style") transfer_weights.sway_from_style = true;
    else if (a == "--timing-bounce-weight" && has_value) transfer_weights.timing_bounce = std::stod(args[++i]);
    else if (a == "--timing-bounce-moving-only") transfer_weights.timing_bounce_moving_only = true;
    else if (a == "--timing-sway-weight" && has_value) transfer_weights.timing_sway = std::stod(args[++i]);
    else if (a == "--timing-owns-rhythm") transfer_weights.timing_owns_rhythm = true;
    else if (a == "--stride-speed-weight" && has_value) transfer_weights.stride_speed = std::stod(args[++i]);
    else if (a == "--foot-weight" && has_value) transfer_weights.foot = std::stod(args[++i]);
    else if (a == "--timing-weight" && has_value) transfer_weights.timing = std::stod(args[++i]);
    else if (a == "--timing-cross-entropy") transfer_weights.timing_cross_entropy = true;
    else if (a == "--init" && has_value) options.init_weights = args[++i];
    else if (a == "--stats-from" && has_value) stats_from = args[++i];
    else if (a == "--style-balance" && has_value) style_balance = std::stod(args[++i]);
    else if (a == "--checkpoint-every" && has_value) options.checkpoint_every = std::stoi(args[++i]);
    else if (a == "--log-every" && has_value) options.log_every = std::stoi(args[++i]);
    else if (a == "--autocast-bf16") options.autocast_bf16 = true;
    else if (a == "--style-to-output") transfer_options.style_to_output = true;
    else if (a == "--trajectory-smoothing" && has_value) transfer_options.trajectory_smoothing = std::stoll(args[++i]);
    else {
      std::cerr << "motionstyle-train " << model << ": unexpected argument '" << a << "'\n" << kUsage;
      return 2;
    }
  }
  if (cache_path.empty()) {
    std::cerr << "motionstyle-train " << model << ": --cache FILE is required\n" << kUsage;
    return 2;
  }
  nn::configure_allocator();
  nn::configure_threads(threads);
  auto cache = load_feature_cache(cache_path);
  if (!cache.ok()) {
    std::cerr << "motionstyle-train: " << cache.message() << "\n";
    return 1;
  }
  std::optional<PinnedStatistics> pinned;
  if (!stats_from.empty()) {
    const std::string source = stats_from + "/manifold.ckpt";
    auto info = nn::read_checkpoint_info(source);
    if (!info.ok()) {
      std::cerr << "motionstyle-train: --stats-from: " << info.message() << "\n";
      return 1;
    }
    pinned = PinnedStatistics{info.value().features, info.value().hip_scale};
    std::fprintf(stderr, "%s: normalised by the statistics of %s\n", model.c_str(), source.c_str());
  }
  const TrainingSet data(std::move(cache).value(), 60, pinned ? &*pinned : nullptr, style_balance);
  std::unique_ptr<ModelTrainer> trainer;
  if (model == "contact_net") {
    trainer = make_contact_net_trainer({});
    if (!steps_given) options.steps = 6000;
    options.batch = std::max(options.batch, 64);
  } else if (model == "style_classifier") {
    nn::StyleClassifierOptions o;
    o.styles = static_cast<int64_t>(data.cache().styles.size());
    trainer = make_style_classifier_trainer(o, mixup);
    if (!steps_given) options.steps = 6000;
  } else if (model == "manifold") {
    trainer = make_manifold_trainer({}, beta, spread_weight);
    if (!steps_given) options.steps = 30000;
    options.learning_rate = std::min(options.learning_rate, 5e-4);
  } else if (model == "transfer_net") {
    auto frozen = nn::ModelBundle::Load(options.out_dir);
    if (!frozen.ok()) {
      std::cerr << "motionstyle-train: the transfer net trains against the other models: "
                << frozen.message() << "\n";
      return 1;
    }
    if (frozen.value()->data_hash() != data.cache().data_hash) {
      std::cerr << "motionstyle-train: the models in " << options.out_dir << " were trained on other data\n";
      return 1;
    }
    trainer = make_transfer_net_trainer(transfer_options, frozen.value(), transfer_weights);
    if (!steps_given) options.steps = 5000;
    options.batch = std::min(options.batch, 16);
    options.learning_rate = std::min(options.learning_rate, 5e-4);
  } else {
    std::cerr << "motionstyle-train: unknown model '" << model << "'\n" << kUsage;
    return 2;
  }
  std::fprintf(stderr, "%s: %zu training / %zu validation clips, %lld steps of %d windows, %d threads\n",
               model.c_str(), data.clips(Split::kTrain).size(), data.clips(Split::kValidation).size(),
               static_cast<long long>(options.steps), options.batch, threads);
  auto metrics = run_training(*trainer, data, options);
  if (!metrics.ok()) {
    std::cerr << "motionstyle-train: " << metrics.message() << "\n";
    return 1;
  }
  std::printf("%s: %s\n", model.c_str(), metrics.value().c_str());
  return 0;
}

// How with_models_and_data reads a cache against the models.
enum class CacheOf {
  kTheirTrainingData,  // It must be the data they were trained on (its hash theirs).
  kAnyData,            // It may hold more: normalised by the models' statistics, as a fine-tune sees it.
};

// Loads the models and a cache (intra-op `threads`), and runs `use` on them; the exit status: 1,
// with the reason printed, when either does not load or (kTheirTrainingData) they do not match.
int with_models_and_data(const std::string& models_dir, const std::string& cache_path,
                         const std::function<void(const nn::ModelBundle&, const TrainingSet&)>& use,
                         CacheOf cache_of = CacheOf::kTheirTrainingData, int threads = 1) {
  nn::configure_allocator();
  nn::configure_threads(threads);
  auto models = nn::ModelBundle::Load(models_dir);
  if (!models.ok()) {
    std::cerr << "motionstyle-train: " << models.message() << "\n";
    return 1;
  }
  auto cache = load_feature_cache(cache_path);
  if (!cache.ok()) {
    std::cerr << "motionstyle-train: " << cache.message() << "\n";
    return 1;
  }
  if (cache_of == CacheOf::kAnyData) {
    const PinnedStatistics pinned{models.value()->feature_stats(), models.value()->hip_scale()};
    const TrainingSet data(std::move(cache).value(), models.value()->window(), &pinned, 0.5);
    use(*models.value(), data);
    return 0;
  }
  if (cache.value().data_hash != models.value()->data_hash()) {
    std::cerr << "motionstyle-train: the models were trained on other data than " << cache_path << "\n";
    return 1;
  }
  const TrainingSet data(std::move(cache).value(), models.value()->window());
  use(*models.value(), data);
  return 0;
}

int run_report(const std::vector<std::string>& args) {
  std::string models_dir = "models/default", cache_path;
  ReportOptions options;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--models" && i + 1 < args.size()) models_dir = args[++i];
    else if (args[i] == "--cache" && i + 1 < args.size()) cache_path = args[++i];
    else if (args[i] == "--samples" && i + 1 < args.size()) options.prior_samples = std::stoi(args[++i]);
    else {
      std::cerr << "motionstyle-train report: unexpected argument '" << args[i] << "'\n" << kUsage;
      return 2;
    }
  }
  return with_models_and_data(models_dir, cache_path, [&](const nn::ModelBundle& models, const TrainingSet& data) {
    std::printf("%s\n", measure_models(models, data, options).c_str());
  });
}

int run_probe(const std::vector<std::string>& args) {
  std::string models_dir = "models/default", cache_path;
  ManifoldProbeOptions options;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--models" && i + 1 < args.size()) models_dir = args[++i];
    else if (args[i] == "--cache" && i + 1 < args.size()) cache_path = args[++i];
    else if (args[i] == "--batches" && i + 1 < args.size()) options.max_batches = std::stoi(args[++i]);
    else if (args[i] == "--steps" && i + 1 < args.size()) options.steps = std::stoi(args[++i]);
    else if (args[i] == "--variants" && i + 1 < args.size()) options.variants = std::stoi(args[++i]);
    else if (args[i] == "--styles" && i + 1 < args.size()) {
      std::stringstream list(args[++i]);
      for (std::string name; std::getline(list, name, ',');) options.styles.push_back(name);
    } else {
      std::cerr << "motionstyle-train probe: unexpected argument '" << args[i] << "'\n" << kUsage;
      return 2;
    }
  }
  return with_models_and_data(models_dir, cache_path, [&](const nn::ModelBundle& models, const TrainingSet& data) {
    std::printf("%s", probe_manifold_posture(models, data, options).c_str());
  });
}

int run_style_code(const std::vector<std::string>& args) {
  std::string models_dir = "models/default", cache_path, out;
  std::vector<std::string> styles;
  StyleCodeFitOptions options;
  int threads = 1;
  for (size_t i = 0; i < args.size(); ++i) {
    const bool has_value = i + 1 < args.size();
    if (args[i] == "--models" && has_value) models_dir = args[++i];
    else if (args[i] == "--cache" && has_value) cache_path = args[++i];
    else if (args[i] == "--out" && has_value) out = args[++i];
    else if (args[i] == "--steps" && has_value) options.steps = std::stoi(args[++i]);
    else if (args[i] == "--rate" && has_value) options.rate = std::stod(args[++i]);
    else if (args[i] == "--threads" && has_value) threads = std::stoi(args[++i]);
    else if (args[i] == "--styles" && has_value) {
      std::stringstream list(args[++i]);
      for (std::string name; std::getline(list, name, ',');) styles.push_back(name);
    } else {
      std::cerr << "motionstyle-train style_code: unexpected argument '" << args[i] << "'\n" << kUsage;
      return 2;
    }
  }
  if (cache_path.empty() || out.empty() || styles.empty()) {
    std::cerr << "motionstyle-train style_code: --cache, --styles and --out are required\n" << kUsage;
    return 2;
  }
  int status = 0;
  const int loaded = with_models_and_data(models_dir, cache_path, [&](const nn::ModelBundle& models, const TrainingSet& data) {
    std::printf("| style | posture loss, training pairs: start / fitted | validation takes: start / fitted (pairs) |\n"
                "|---|---|---|\n");
    for (const std::string& style : styles) {
      auto fit = fit_style_code(models, data, style, options);
      if (!fit.ok()) {
        std::cerr << "motionstyle-train style_code: " << fit.message() << "\n";
        status = 1;
        return;
      }
      const std::string path = out + "/" + style + ".code.json";
      std::ofstream(path) << style_code_json(fit.value(), options, data.cache().data_hash);
      std::printf("| %s | %.4f / %.4f | %.4f / %.4f (%ld) |\n", style.c_str(), fit.value().train_before,
                  fit.value().train_after, fit.value().validation_before, fit.value().validation_after,
                  fit.value().validation_pairs);
      std::fflush(stdout);
    }
  }, CacheOf::kAnyData, threads);
  return loaded != 0 ? loaded : status;
}

int run_style_takes(const std::vector<std::string>& args) {
  std::string data, out;
  std::vector<std::string> styles;
  StyleTakeOptions options;
  for (size_t i = 0; i < args.size(); ++i) {
    const bool has_value = i + 1 < args.size();
    if (args[i] == "--data" && has_value) data = args[++i];
    else if (args[i] == "--out" && has_value) out = args[++i];
    else if (args[i] == "--seconds" && has_value) options.seconds = std::stod(args[++i]);
    else if (args[i] == "--decimals" && has_value) options.decimals = std::stoi(args[++i]);
    else if (args[i] == "--min-seconds" && has_value) options.min_seconds = std::stod(args[++i]);
    else if (args[i] == "--styles" && has_value) {
      std::stringstream list(args[++i]);
      for (std::string name; std::getline(list, name, ',');) styles.push_back(name);
    } else {
      std::cerr << "motionstyle-train style_takes: unexpected argument '" << args[i] << "'\n" << kUsage;
      return 2;
    }
  }
  if (data.empty() || out.empty() || styles.empty()) {
    std::cerr << "motionstyle-train style_takes: --data, --styles and --out are required\n" << kUsage;
    return 2;
  }
  auto index = index_dataset(data);
  if (!index.ok()) {
    std::cerr << "motionstyle-train style_takes: " << index.message() << "\n";
    return 1;
  }
  // The clip bundled as OUT/STYLE.bvh: the index's clip of the same frame count and first frame.
  std::vector<std::string> bundled;
  for (const std::string& style : styles) {
    auto clip = read_bvh_file(out + "/" + style + ".bvh");
    if (!clip.ok()) continue;
    for (const ClipEntry& entry : index.value().clips) {
      if (entry.style != style) continue;
      auto other = read_bvh_file(entry.path);
      if (other.ok() && other.value().frames == clip.value().frames &&
          std::equal(other.value().values.begin(), other.value().values.begin() + other.value().stride(),
                     clip.value().values.begin(), [](double a, double b) { return std::fabs(a - b) < 1e-4; })) {
        bundled.push_back(entry.name);
      }
    }
  }
  auto written = write_style_takes(index.value(), styles, bundled, out, options);
  if (!written.ok()) {
    std::cerr << "motionstyle-train style_takes: " << written.message() << "\n";
    return 1;
  }
  for (const WrittenTake& take : written.value()) {
    std::printf("%s <- %s (%d frames)\n", take.path.c_str(), take.clip.c_str(), take.frames);
  }
  return 0;
}

}  // namespace
}  // namespace motionstyle

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + std::min(argc, 2), argv + argc);
  const std::string command = argc > 1 ? argv[1] : "";
  if (command == "cache") return motionstyle::run_cache(args);
  if (command == "report") return motionstyle::run_report(args);
  if (command == "probe") return motionstyle::run_probe(args);
  if (command == "style_code") return motionstyle::run_style_code(args);
  if (command == "style_takes") return motionstyle::run_style_takes(args);
  if (command == "contact_net" || command == "style_classifier" || command == "manifold" ||
      command == "transfer_net") {
    return motionstyle::run_model(command, args);
  }
  if (command == "-h" || command == "--help") {
    std::cout << motionstyle::kUsage;
    return 0;
  }
  std::cerr << motionstyle::kUsage;
  return 2;
}
