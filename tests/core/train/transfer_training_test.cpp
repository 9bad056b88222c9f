#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>

#include "core/nn/model_options.h"
#include "core/nn/hip_path.h"
#include "core/train/transfer_trainer.h"
#include "test_support.h"
#include "tiny_frozen_models.h"

namespace motionstyle {
namespace {

namespace fs = std::filesystem;

TEST(ProjectHipPath, IntegratesStraightAndTurningPaths) {
  // 2 cm forward per frame: (0, 2), (0, 4), ...
  torch::Tensor straight = torch::zeros({1, 5, 4});
  straight.select(2, 2).fill_(2.0);
  const torch::Tensor path = nn::project_hip_path(straight);
  EXPECT_NEAR(path[0][4][1].item<float>(), 10.0f, 1e-5);
  EXPECT_NEAR(path[0][4][0].item<float>(), 0.0f, 1e-5);
  // Turning left by pi/2 on the first frame: forward becomes +x.
  torch::Tensor turned = straight.clone();
  turned[0][0][3] = static_cast<float>(M_PI / 2);
  const torch::Tensor p = nn::project_hip_path(turned);
  EXPECT_NEAR(p[0][4][0].item<float>(), 10.0f, 1e-4);
  EXPECT_NEAR(p[0][4][1].item<float>(), 0.0f, 1e-4);
}

TEST(TransferNet, MixingCodesInterpolatesEachFactorAlone) {
  nn::TransferNet net;
  net->eval();
  torch::NoGradGuard no_grad;
  const torch::Tensor a = torch::randn({1, 60, 252}), b = torch::randn({1, 60, 252});
  const torch::Tensor ha = torch::randn({1, 60, 4}), hb = torch::randn({1, 60, 4});
  const torch::Tensor pa = torch::rand({1, 60, 2}), pb = torch::rand({1, 60, 2});
  const nn::TransferCodes ca{net->encode_style(a), net->encode_contact_timing(pa, ha), net->encode_trajectory(ha)};
  const nn::TransferCodes cb{net->encode_style(b), net->encode_contact_timing(pb, hb), net->encode_trajectory(hb)};
  EXPECT_EQ(ca.contact_timing.sizes(), (std::vector<int64_t>{1, 64, 15}));
  const nn::TransferCodes half = nn::mix_codes(ca, cb, 0.5, 0.0, 1.0);
  EXPECT_TRUE(torch::allclose(half.style, (ca.style + cb.style) / 2, 1e-5, 1e-6));
  EXPECT_TRUE(torch::equal(half.contact_timing, ca.contact_timing));
  EXPECT_TRUE(torch::allclose(half.trajectory, cb.trajectory));
  const nn::TransferOutput out = net->decode(half, 60);
  EXPECT_EQ(out.hip.sizes(), (std::vector<int64_t>{1, 60, 4}));
  EXPECT_EQ(out.latent.sizes(), (std::vector<int64_t>{1, 4, 32}));
}

// With trajectory_smoothing the trajectory code keeps the path and drops the stride: a step's
// rise and fall (every 15 frames) added to a slowly turning path moves z_tj a small fraction
// of what it moves it with h read whole. The option round-trips through the model's JSON and
// reads as off from files made before it.
TEST(TransferNet, TrajectorySmoothingKeepsThePathAndLeavesTheSteps) {
  const torch::Tensor t = torch::arange(60, torch::kFloat).view({1, 60, 1});
  const torch::Tensor path = torch::cat({0.5 + 0.01 * t, torch::zeros_like(t), 1.0 + 0.0 * t, 0.02 + 0.0 * t}, 2);
  const torch::Tensor step = torch::sin(t * (2 * M_PI / 15.0));
  const torch::Tensor stepping = path + torch::cat({0.3 * step, 0.5 * step, 0.4 * step, torch::zeros_like(t)}, 2);
  const auto moved_by_steps = [&](int64_t smoothing) {
    torch::manual_seed(5);
    nn::TransferNetOptions options;
    options.trajectory_smoothing = smoothing;
    nn::TransferNet net(options);
    net->eval();
    torch::NoGradGuard no_grad;
    return (net->encode_trajectory(stepping) - net->encode_trajectory(path)).abs().mean().item<double>();
  };
  const double whole = moved_by_steps(0), smoothed = moved_by_steps(31);
  ASSERT_GT(whole, 1e-3);
  EXPECT_LT(smoothed, 0.3 * whole);

  nn::TransferNetOptions options;
  options.trajectory_smoothing = 31;
  EXPECT_EQ(nn::transfer_net_options_from_json(nn::to_json(options)).value().trajectory_smoothing, 31);
  auto old = nlohmann::json::parse(nn::to_json(options));
  old.erase("trajectory_smoothing");
  EXPECT_EQ(nn::transfer_net_options_from_json(old.dump()).value().trajectory_smoothing, 0);
}

// A tiny frozen bundle built from the sample clips' statistics, with the sample clips as data.
struct TinyTransferSetup {
  fs::path root;
  std::unique_ptr<TrainingSet> data;
  std::shared_ptr<const nn::ModelBundle> frozen;
  std::string models;
  nn::TransferNetOptions options;
};

TinyTransferSetup tiny_transfer_setup(const std::string& name) {
  TinyTransferSetup t;
  t.root = fs::path(motionstyle::testing::scratch_dir()) / name;
  fs::remove_all(t.root);
  fs::create_directories(t.root / "layout" / "data");
  for (const std::string& clip : testing::sample_names()) {
    fs::copy_file(testing::sample_path(clip), t.root / "layout" / "data" / (clip + ".bvh"));
  }
  auto cache = build_feature_cache(index_bandai_namco((t.root / "layout").string()).value(), 2).value();
  cache.clips[0].split = Split::kValidation;
  cache.clips[5].split = Split::kValidation;
  t.data = std::make_unique<TrainingSet>(std::move(cache), 60);
  const TrainingSet& data = *t.data;
  t.models = (t.root / "models").string();
  fs::create_directories(t.models);
  testing::save_tiny_frozen_models(data, t.models);
  auto frozen = nn::ModelBundle::Load(t.models);
  if (!frozen.ok()) throw std::runtime_error(frozen.message());
  t.frozen = frozen.value();
  t.options.model_dim = 32;
  t.options.feedforward = 64;
  t.options.layers = 1;
  t.options.style_dim = 32;
  t.options.code_channels = 16;
  return t;
}

double named(const Losses& losses, const std::string& name) {
  for (const auto& [key, value] : losses) {
    if (key == name) return value;
  }
  ADD_FAILURE() << "no loss named " << name;
  return 0;
}

// The optional terms are logged at any weight, and each enters the total at its weight: a flag
// the trainer parsed but never added would leave the total unchanged.
TEST(Training, TransferNetAddsEachOptionalTermAtItsWeight) {
  const TinyTransferSetup t = tiny_transfer_setup("motionstyle_transfer_terms");
  const auto two_steps = [&](const TransferLossWeights& weights) {
    torch::manual_seed(7);
    auto trainer = make_transfer_net_trainer(t.options, t.frozen, weights);
    std::mt19937 rng(3);
    std::vector<std::pair<double, Losses>> steps;
    for (int i = 0; i < 2; ++i) {  // The first takes the content's timing, the second the style's.
      auto [total, losses] = trainer->loss(*t.data, rng, 8, 0.0);
      steps.emplace_back(total.item<double>(), losses);
    }
    return std::pair{steps, nlohmann::json::parse(trainer->hyper_parameters())};
  };
  const auto [plain, plain_parameters] = two_steps({});
  TransferLossWeights weighted;
  weighted.timing_bounce = 2.0;
  weighted.stride_speed = 3.0;
  weighted.timing_sway = 4.0;
  const auto [with_terms, parameters] = two_steps(weighted);
  EXPECT_DOUBLE_EQ(parameters["timing_bounce_weight"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(parameters["stride_speed_weight"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(parameters["timing_sway_weight"].get<double>(), 4.0);
  // The content's timing: neither term applies.
  EXPECT_NEAR(with_terms[0].first, plain[0].first, 1e-5);
  const Losses& style_step = plain[1].second;
  const double added = 2.0 * named(style_step, "timing_bounce") + 3.0 * named(style_step, "stride_speed") +
                       4.0 * named(style_step, "timing_sway");
  ASSERT_GT(named(style_step, "timing_sway"), 1e-6);
  ASSERT_GT(added, 1e-4);
  EXPECT_NEAR(with_terms[1].first - plain[1].first, added, 1e-4 * (1.0 + added));

  // Held on moving pairs only, the bounce and sway terms average over fewer pairs, or are 0 with none.
  TransferLossWeights moving = weighted;
  moving.timing_bounce_moving_only = true;
  const auto [masked, masked_parameters] = two_steps(moving);
  EXPECT_TRUE(masked_parameters["timing_bounce_moving_only"].get<bool>());
  EXPECT_NEAR(named(masked[1].second, "stride_speed"), named(style_step, "stride_speed"), 1e-6);
  EXPECT_NEAR(masked[1].first - plain[1].first,
              2.0 * named(masked[1].second, "timing_bounce") + 3.0 * named(style_step, "stride_speed") +
                  4.0 * named(masked[1].second, "timing_sway"),
              1e-4 * (1.0 + added));

  // The posture loss's spread weight changes the posture term, and is recorded.
  TransferLossWeights spread;
  spread.posture_spread = 3.0;
  const auto [spread_steps, spread_parameters] = two_steps(spread);
  EXPECT_DOUBLE_EQ(spread_parameters["posture_spread"].get<double>(), 3.0);
  EXPECT_GT(std::fabs(named(spread_steps[0].second, "posture") - named(plain[0].second, "posture")), 1e-6);

  // The frozen classifier's cross-entropy on the output enters at its weight on every step.
  TransferLossWeights classified;
  classified.classifier = 0.5;
  const auto [classified_steps, classified_parameters] = two_steps(classified);
  EXPECT_DOUBLE_EQ(classified_parameters["classifier_weight"].get<double>(), 0.5);
  for (int i = 0; i < 2; ++i) {
    const double term = named(classified_steps[i].second, "classifier");
    ASSERT_GT(term, 1e-4);
    EXPECT_NEAR(classified_steps[i].first - plain[i].first, 0.5 * term, 1e-4 * (1.0 + term));
  }

  // Each loss on mixes enters at its weight. They draw their weights after every other term, so
  // the first step's other terms are the plain run's. The classifier's cross-entropy against two
  // labels is positive on a network that knows nothing; the posture loss on mixes has targets on
  // the tiny set's grid (every content in every style), so it is above 0 too.
  const auto expect_mix_term = [&](TransferLossWeights weights, const char* term_name, const char* parameter) {
    SCOPED_TRACE(term_name);
    const auto [steps, parameters] = two_steps(weights);
    EXPECT_DOUBLE_EQ(parameters[parameter].get<double>(), 0.5);
    const double term = named(steps[0].second, term_name);
    ASSERT_GT(term, 1e-4);
    EXPECT_TRUE(std::isfinite(term));
    EXPECT_NEAR(steps[0].first - plain[0].first, 0.5 * term, 1e-4 * (1.0 + term));
    EXPECT_NEAR(named(steps[0].second, "posture"), named(plain[0].second, "posture"), 1e-6);
  };
  TransferLossWeights mixed, mixed_posture;
  mixed.mix = 0.5;
  mixed_posture.mix_posture = 0.5;
  expect_mix_term(mixed, "mix", "mix_weight");
  expect_mix_term(mixed_posture, "mix_posture", "mix_posture_weight");

  // L_ctt as cross-entropy of f_delta(H)'s logits against the thresholded contacts: larger
  // than the squared difference of probabilities (which is at most 1 per frame and small
  // where both agree), and it replaces that term at the same weight.
  TransferLossWeights cross_entropy;
  cross_entropy.timing_cross_entropy = true;
  const auto [entropy_steps, entropy_parameters] = two_steps(cross_entropy);
  EXPECT_TRUE(entropy_parameters["timing_cross_entropy"].get<bool>());
  EXPECT_GT(named(entropy_steps[0].second, "ctt"), named(plain[0].second, "ctt") + 1e-3);
  EXPECT_NEAR(entropy_steps[0].first - plain[0].first,
              0.5 * (named(entropy_steps[0].second, "ctt") - named(plain[0].second, "ctt")), 1e-4);

  // With the sway the style's, H is held to the content's h on the sideways and yaw channels by
  // their slow part only: less to pay where the timing is the content's, the same where it is
  // the style clip's (only the path holds H there). The posture it decodes is the same; only
  // what its gradient reaches differs.
  TransferLossWeights sway;
  sway.sway_from_style = true;
  const auto [sway_steps, sway_parameters] = two_steps(sway);
  EXPECT_TRUE(sway_parameters["sway_from_style"].get<bool>());
  EXPECT_LT(named(sway_steps[0].second, "tj"), named(plain[0].second, "tj") - 1e-6);
  EXPECT_NEAR(named(sway_steps[1].second, "tj"), named(plain[1].second, "tj"), 1e-6);
  EXPECT_NEAR(named(sway_steps[0].second, "posture"), named(plain[0].second, "posture"), 1e-6);
}

// Each of the first two steps' gradient on the network's parameters, flattened into one tensor.
std::vector<torch::Tensor> step_gradients(const TinyTransferSetup& t, const TransferLossWeights& weights) {
  torch::manual_seed(7);
  auto trainer = make_transfer_net_trainer(t.options, t.frozen, weights);
  std::mt19937 rng(3);
  std::vector<torch::Tensor> out;
  for (int i = 0; i < 2; ++i) {  // The first takes the content's timing, the second the style's.
    for (torch::Tensor& p : trainer->parameters()) p.mutable_grad() = torch::Tensor();
    trainer->loss(*t.data, rng, 8, 0.0).first.backward();
    std::vector<torch::Tensor> flat;
    for (const torch::Tensor& p : trainer->parameters()) {
      if (p.grad().defined()) flat.push_back(p.grad().flatten().clone());
    }
    out.push_back(torch::cat(flat));
  }
  return out;
}

// With the timing clip's rhythm its own, the posture loss reaches H only on the steps whose
// timing is the content's: there the gradient is the same as without the option, and where the
// timing is the style clip's it is that of a posture loss decoded from a detached H.
TEST(Training, TransferNetPostureLeavesTheTimingClipsRhythmToIt) {
  const TinyTransferSetup t = tiny_transfer_setup("motionstyle_transfer_rhythm");
  TransferLossWeights reaching;
  reaching.posture = 4.0;
  reaching.bounce_from_style = true;
  reaching.sway_from_style = true;
  TransferLossWeights owned = reaching;
  owned.timing_owns_rhythm = true;
  TransferLossWeights detached;  // The posture loss through a detached H on every step.
  detached.posture = 4.0;
  const auto a = step_gradients(t, reaching), b = step_gradients(t, owned), c = step_gradients(t, detached);
  ASSERT_EQ(a[0].numel(), b[0].numel());
  EXPECT_TRUE(torch::allclose(a[0], b[0], 1e-5, 1e-7));
  EXPECT_GT((a[1] - b[1]).abs().max().item<double>(), 1e-6);
  // There L_tj holds only the path, whatever the flags: the gradient is the detached run's.
  EXPECT_TRUE(torch::allclose(b[1], c[1], 1e-5, 1e-7));
}

TEST(Training, TransferNetLossFallsAgainstFrozenModels) {
  const TinyTransferSetup t = tiny_transfer_setup("motionstyle_transfer");
  const TrainingSet& data = *t.data;
  const std::string& models = t.models;
  const fs::path& root = t.root;
  const nn::TransferNetOptions& to = t.options;
  auto frozen = t.frozen;
  TrainerOptions o;
  o.work_dir = (root / "work").string();
  o.out_dir = models;
  o.steps = 30;
  o.batch = 8;
  o.log_every = 5;
  o.learning_rate = 2e-3;
  auto trainer = make_transfer_net_trainer(to, frozen);
  auto metrics = run_training(*trainer, data, o);
  ASSERT_TRUE(metrics.ok()) << metrics.message();
  EXPECT_NE(metrics.value().find("style_accuracy"), std::string::npos);

  std::ifstream csv(o.work_dir + "/transfer_net_loss.csv");
  std::vector<double> totals;
  for (std::string line; std::getline(csv, line);) {
    const size_t at = line.find("total=") + 6;
    totals.push_back(std::stod(line.substr(at, line.find(',', at) - at)));
  }
  ASSERT_EQ(totals.size(), 6u);
  EXPECT_LT(totals.back() + totals[4], totals[0] + totals[1]);
  // The manifold stayed frozen, and the bundle now includes the transfer net.
  auto reloaded = nn::ModelBundle::Load(models);
  ASSERT_TRUE(reloaded.ok()) << reloaded.message();
  EXPECT_FALSE(reloaded.value()->transfer_net().is_empty());
  for (const auto& p : frozen->manifold()->named_parameters()) {
    EXPECT_TRUE(torch::equal(p.value(), reloaded.value()->manifold()->named_parameters()[p.key()])) << p.key();
  }
}

}  // namespace
}  // namespace motionstyle
