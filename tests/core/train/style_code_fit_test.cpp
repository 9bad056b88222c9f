// A style code fitted for a style by example (core/train/style_code_fit.h), on the sample clips
// and the bundled networks.
#include "core/train/style_code_fit.h"

#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/train/dataset.h"
#include "core/train/feature_cache.h"
#include "test_support.h"

namespace motionstyle {
namespace {

namespace fs = std::filesystem;

TEST(StyleCodeFit, TheFittedCodePerformsTheContentsNearerTheStylesTakes) {
  const fs::path root = fs::path(testing::scratch_dir()) / "style_code_fit";
  fs::remove_all(root);
  fs::create_directories(root / "layout" / "data");
  for (const std::string& clip : testing::sample_names()) {
    fs::copy_file(testing::sample_path(clip), root / "layout" / "data" / (clip + ".bvh"));
  }
  // Every sample trains; the walks and runs are contents in several styles, elderly among them.
  auto cache = build_feature_cache(index_bandai_namco((root / "layout").string()).value(), 2).value();
  for (CachedClip& clip : cache.clips) clip.split = Split::kTrain;
  auto bundle = nn::ModelBundle::Load(testing::source_path("models/default"));
  ASSERT_TRUE(bundle.ok()) << bundle.message();
  // Seen by the bundle's statistics, as `motionstyle-train style_code` sees a cache.
  const PinnedStatistics pinned{bundle.value()->feature_stats(), bundle.value()->hip_scale()};
  const TrainingSet data(std::move(cache), 60, &pinned);

  StyleCodeFitOptions options;
  options.steps = 40;
  options.batch = 8;
  options.rate = 0.1;
  auto fit = fit_style_code(*bundle.value(), data, "elderly", options);
  ASSERT_TRUE(fit.ok()) << fit.message();
  EXPECT_EQ(fit.value().code.size(), 128u);
  EXPECT_LT(fit.value().train_after, 0.95 * fit.value().train_before);
  EXPECT_EQ(fit.value().validation_pairs, 0) << "no validation split here";
  const nlohmann::json j = nlohmann::json::parse(style_code_json(fit.value(), options, "hash"));
  EXPECT_EQ(j["style"], "elderly");
  EXPECT_EQ(j["code"].size(), 128u);
  EXPECT_FALSE(fit_style_code(*bundle.value(), data, "grumpy", options).ok());
}

}  // namespace
}  // namespace motionstyle
