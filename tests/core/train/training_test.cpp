#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/nn/checkpoint.h"
#include "core/train/model_trainers.h"
#include "test_support.h"

namespace motionstyle {
namespace {

namespace fs = std::filesystem;

const TrainingSet& sample_training_set() {
  static const TrainingSet set = [] {
    const fs::path root = fs::path(motionstyle::testing::scratch_dir()) / "motionstyle_training_layout";
    fs::remove_all(root);
    fs::create_directories(root / "data");
    for (const std::string& name : testing::sample_names()) {
      fs::copy_file(testing::sample_path(name), root / "data" / (name + ".bvh"));
    }
    auto cache = build_feature_cache(index_bandai_namco(root.string()).value(), 2).value();
    // The samples all fall in the training split; hold two out so evaluation has data.
    cache.clips[0].split = Split::kValidation;
    cache.clips[5].split = Split::kValidation;
    return TrainingSet(std::move(cache), 60);
  }();
  return set;
}

// Mean of the first logged loss of the first and the last `n` log lines of a loss CSV.
std::pair<double, double> first_and_last_loss(const std::string& csv, int n) {
  std::ifstream in(csv);
  std::vector<double> losses;
  for (std::string line; std::getline(in, line);) {
    const size_t eq = line.find('=');
    losses.push_back(std::stod(line.substr(eq + 1, line.find(',', eq) - eq - 1)));
  }
  double first = 0, last = 0;
  for (int i = 0; i < n; ++i) {
    first += losses[i] / n;
    last += losses[losses.size() - 1 - i] / n;
  }
  return {first, last};
}

TrainerOptions options_for(const std::string& name, int64_t steps) {
  TrainerOptions o;
  o.work_dir = (fs::path(motionstyle::testing::scratch_dir()) / (name + "_work")).string();
  o.out_dir = (fs::path(motionstyle::testing::scratch_dir()) / (name + "_out")).string();
  fs::remove_all(o.work_dir);
  o.steps = steps;
  o.batch = 16;
  o.log_every = 5;
  o.checkpoint_every = 20;
  o.seed = 11;
  return o;
}

TEST(TrainingSet, NormalisesWithTrainingStatisticsAndMirrorsConsistently) {
  const TrainingSet& data = sample_training_set();
  EXPECT_EQ(data.hip_scale().size(), 4u);
  EXPECT_GT(data.hip_scale()[2], data.hip_scale()[0]);  // Forward speed varies more than sideways.
  std::mt19937 rng(1);
  const WindowBatch plain = data.sample(rng, 8, Split::kTrain, 0.0);
  EXPECT_EQ(plain.features.sizes(), (std::vector<int64_t>{8, 60, 252}));
  EXPECT_LT(plain.features.abs().mean().item<float>(), 3.f);
  std::vector<float> a(60 * 252), b(60 * 252), ha(240), hb(240), ca(120), cb(120);
  const int clip = data.clips(Split::kTrain)[0];
  data.window_into(clip, 0, false, a.data(), ha.data(), ca.data());
  data.window_into(clip, 0, true, b.data(), hb.data(), cb.data());
  EXPECT_FLOAT_EQ(hb[2], ha[2]);   // Forward speed is kept.
  EXPECT_FLOAT_EQ(hb[0], -ha[0]);  // Sideways flips.
  EXPECT_EQ(cb[0], ca[1]);
}

TEST(TrainingSet, PinnedStatisticsReplaceTheCachesOwn) {
  const TrainingSet& own = sample_training_set();
  PinnedStatistics pinned{NormalizationStats(std::vector<float>(252, 1.f), std::vector<float>(252, 2.f)),
                          {1.f, 2.f, 3.f, 4.f}};
  const TrainingSet set(own.cache(), 60, &pinned);
  EXPECT_EQ(set.feature_stats().mean(), pinned.features.mean());
  EXPECT_EQ(set.hip_scale(), pinned.hip_scale);
  std::vector<float> f(60 * 252), h(240), c(120), raw_h(240);
  const int clip = set.clips(Split::kTrain)[0];
  set.window_into(clip, 0, false, f.data(), h.data(), c.data());
  const CachedClip& cached = set.cache().clips[clip];
  EXPECT_FLOAT_EQ(f[7], (cached.features[7] - 1.f) / 2.f);
  EXPECT_FLOAT_EQ(h[2], cached.hip[2] / 3.f);
}

TEST(TrainingSet, StyleBalanceDrawsAStyleOfFewClipsAsOftenAsOneOfMany) {
  // Every sample but one relabelled to one style: that style then has 8 of the 9 training clips.
  FeatureCache cache = sample_training_set().cache();
  const int rare = cache.clips[1].style;
  const int common = (rare + 1) % static_cast<int>(cache.styles.size());
  for (size_t i = 0; i < cache.clips.size(); ++i) {
    if (i != 1) cache.clips[i].style = common;
  }
  const auto share_of_rare = [&](double balance) {
    const TrainingSet set(cache, 60, nullptr, balance);
    std::mt19937 rng(5);
    const WindowBatch b = set.sample(rng, 4000, Split::kTrain, 0.0);
    return (b.styles == rare).to(torch::kFloat).mean().item<float>();
  };
  const float uniform = share_of_rare(0), half = share_of_rare(0.5), whole = share_of_rare(1);
  EXPECT_LT(uniform, 0.2f);
  EXPECT_GT(half, uniform + 0.05f);
  EXPECT_NEAR(whole, 0.5f, 0.04f);
}

TEST(TrainingSet, SamplesTheRealWindowOfAContentInAnotherStyle) {
  const TrainingSet& data = sample_training_set();
  const FeatureCache& cache = data.cache();
  // A pair that has a training clip (each sample is the only clip of its pair), and a style
  // in which the samples hold no clip of that content.
  const int clip = data.clips(Split::kTrain)[0];
  const int content = cache.clips[clip].content, style = cache.clips[clip].style;
  int missing_style = -1;
  for (int s = 0; s < static_cast<int>(cache.styles.size()) && missing_style < 0; ++s) {
    missing_style = s;
    for (const CachedClip& c : cache.clips) {
      if (c.content == content && c.style == s) missing_style = -1;
    }
  }
  ASSERT_GE(missing_style, 0);
  std::mt19937 rng(3);
  const auto [b, found] = data.sample_matching(
      rng, {{content, style, false}, {content, style, true}, {content, missing_style, false}}, Split::kTrain);
  EXPECT_TRUE(torch::equal(found, torch::tensor({1.f, 1.f, 0.f})));
  EXPECT_EQ(b.features[2].abs().sum().item<float>(), 0.f);
  EXPECT_TRUE(b.mirrored[1].item<bool>());
  EXPECT_EQ(b.styles[2].item<int64_t>(), missing_style);
  // The others are windows of that clip, mirrored as asked.
  const auto is_window_of_clip = [&](const torch::Tensor& window, bool mirrored) {
    std::vector<float> f(60 * 252), h(240), c(120);
    for (int start = 0; start + 60 <= cache.clips[clip].frames; ++start) {
      data.window_into(clip, start, mirrored, f.data(), h.data(), c.data());
      if (torch::equal(torch::from_blob(f.data(), {60, 252}), window)) return true;
    }
    return false;
  };
  EXPECT_TRUE(is_window_of_clip(b.features[0], false));
  EXPECT_TRUE(is_window_of_clip(b.features[1], true));
}

// --paired-style: a style clip drawn for a content is of a style that content was taken in,
// so that sample_matching finds the real target; without pairing, mostly not.
TEST(TrainingSet, StyleClipsForAContentAreOfAStyleItWasTakenIn) {
  const TrainingSet& data = sample_training_set();
  const FeatureCache& cache = data.cache();
  std::mt19937 rng(9);
  const WindowBatch contents = data.sample(rng, 400, Split::kTrain, 0.0);
  const auto share_with_target = [&](double paired) {
    const WindowBatch styles = data.sample_styles_for(rng, contents, paired, 0.0);
    int with_target = 0;
    for (int i = 0; i < 400; ++i) {
      const int64_t content = contents.contents[i].item<int64_t>(), style = styles.styles[i].item<int64_t>();
      for (const int clip : data.clips(Split::kTrain)) {
        if (cache.clips[clip].content == content && cache.clips[clip].style == style) {
          ++with_target;
          break;
        }
      }
    }
    return with_target / 400.0;
  };
  EXPECT_EQ(share_with_target(1.0), 1.0);
  EXPECT_LT(share_with_target(0.0), 0.5);  // The samples: ten clips, few of one content.
}

TEST(Training, ContactNetLossFallsAndTrainingResumes) {
  const TrainingSet& data = sample_training_set();
  TrainerOptions o = options_for("contact", 60);
  auto trainer = make_contact_net_trainer({});
  auto metrics = run_training(*trainer, data, o);
  ASSERT_TRUE(metrics.ok()) << metrics.message();
  const auto [first, last] = first_and_last_loss(o.work_dir + "/contact_net_loss.csv", 2);
  EXPECT_LT(last, 0.8 * first);
  auto info = nn::read_checkpoint_info(o.out_dir + "/contact_net.ckpt");
  ASSERT_TRUE(info.ok()) << info.message();
  EXPECT_EQ(info.value().steps, 60);
  EXPECT_NE(info.value().training.find("accuracy_scale_1.0"), std::string::npos);

  // Asking for more steps resumes from the checkpoint instead of starting again.
  o.steps = 70;
  auto resumed_trainer = make_contact_net_trainer({});
  ASSERT_TRUE(run_training(*resumed_trainer, data, o).ok());
  std::ifstream csv(o.work_dir + "/contact_net_loss.csv");
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 14);  // 12 log lines to step 60, then 2 more: no restart from 0.
}

TEST(Training, ManifoldReconstructionLossFalls) {
  nn::ManifoldOptions small;
  small.model_dim = 32;
  small.feedforward = 64;
  small.encoder_layers = 1;
  small.decoder_layers = 1;
  TrainerOptions o = options_for("manifold", 40);
  o.learning_rate = 2e-3;
  auto trainer = make_manifold_trainer(small, 1e-3);
  ASSERT_TRUE(run_training(*trainer, sample_training_set(), o).ok());
  const auto [first, last] = first_and_last_loss(o.work_dir + "/manifold_loss.csv", 2);
  EXPECT_LT(last, 0.9 * first);
}

TEST(Training, StyleClassifierLossFalls) {
  nn::StyleClassifierOptions small;
  small.styles = 7;
  small.hidden = 32;
  TrainerOptions o = options_for("classifier", 40);
  auto trainer = make_style_classifier_trainer(small);
  ASSERT_TRUE(run_training(*trainer, sample_training_set(), o).ok());
  const auto [first, last] = first_and_last_loss(o.work_dir + "/style_classifier_loss.csv", 2);
  EXPECT_LT(last, first);
}

// With mixup, windows are blended and scored against both labels: the same network and batch
// give another loss than without, the share is recorded with the checkpoint, and it still learns.
TEST(Training, StyleClassifierMixupBlendsWindowsAndScoresBothLabels) {
  nn::StyleClassifierOptions small;
  small.styles = 7;
  small.hidden = 32;
  const auto first_loss = [&](double mixup) {
    torch::manual_seed(7);
    auto trainer = make_style_classifier_trainer(small, mixup);
    std::mt19937 rng(3);
    return std::pair{trainer->loss(sample_training_set(), rng, 8, 0.0).first.item<double>(),
                     nlohmann::json::parse(trainer->hyper_parameters())};
  };
  const auto [plain, plain_parameters] = first_loss(0.0);
  const auto [mixed, mixed_parameters] = first_loss(1.0);
  EXPECT_TRUE(std::isfinite(mixed));
  EXPECT_GT(std::fabs(mixed - plain), 1e-4);
  EXPECT_DOUBLE_EQ(plain_parameters["mixup"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(mixed_parameters["mixup"].get<double>(), 1.0);

  TrainerOptions o = options_for("classifier_mixup", 40);
  auto trainer = make_style_classifier_trainer(small, 0.5);
  ASSERT_TRUE(run_training(*trainer, sample_training_set(), o).ok());
  const auto [start, end] = first_and_last_loss(o.work_dir + "/style_classifier_loss.csv", 2);
  EXPECT_LT(end, start);
}

}  // namespace
}  // namespace motionstyle
