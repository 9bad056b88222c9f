#include "core/train/manifold_probe.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/train/dataset.h"
#include "core/train/feature_cache.h"
#include "test_support.h"
#include "tiny_frozen_models.h"

namespace motionstyle {
namespace {

namespace fs = std::filesystem;

// Reads "| variant | style | pairs | before | after | spread | latent |" rows into (variant -> before,
// after) for the "all" style.
std::map<std::string, std::pair<double, double>> overall_rows(const std::string& table) {
  std::map<std::string, std::pair<double, double>> rows;
  std::istringstream lines(table);
  std::string line;
  while (std::getline(lines, line)) {
    std::vector<std::string> cells;
    std::istringstream cell_stream(line);
    std::string cell;
    while (std::getline(cell_stream, cell, '|')) {
      const size_t first = cell.find_first_not_of(' '), last = cell.find_last_not_of(' ');
      cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
    }
    if (cells.size() < 6 || cells[2].rfind("all", 0) != 0) continue;
    rows[cells[1]] = {std::stod(cells[4]), std::stod(cells[5])};
  }
  return rows;
}

// The walks of the sample clips are one content in four styles: validation pairs to fit on. The
// manifold is untrained and the fit short (the test is of the fitting, not of a model), so each
// fit only has to move toward the target.
TEST(ManifoldProbe, FittingTheLatentBringsThePostureCloserTheFreerTheHipTheCloser) {
  const fs::path root = fs::path(testing::scratch_dir()) / "manifold_probe";
  fs::remove_all(root);
  fs::create_directories(root / "layout" / "data");
  for (const std::string& clip : testing::sample_names()) {
    fs::copy_file(testing::sample_path(clip), root / "layout" / "data" / (clip + ".bvh"));
  }
  auto cache = build_feature_cache(index_bandai_namco((root / "layout").string()).value(), 2).value();
  for (CachedClip& clip : cache.clips) {
    if (clip.name.find("_walk_") != std::string::npos) clip.split = Split::kValidation;
  }
  const TrainingSet data(std::move(cache), 60);
  torch::manual_seed(1);
  const std::string models = (root / "models").string();
  fs::create_directories(models);
  testing::save_tiny_frozen_models(data, models);
  auto bundle = nn::ModelBundle::Load(models);
  ASSERT_TRUE(bundle.ok()) << bundle.message();

  ManifoldProbeOptions options;
  options.steps = 12;
  const std::string table = probe_manifold_posture(*bundle.value(), data, options);
  const auto rows = overall_rows(table);
  ASSERT_EQ(rows.count("content's h"), 1u) << table;
  ASSERT_EQ(rows.count("content's h, all free"), 1u) << table;
  ASSERT_EQ(rows.count("another real window (no fit)"), 1u) << table;
  ASSERT_EQ(rows.count("content's h, the target's encoded latent (no fit)"), 1u) << table;
  EXPECT_EQ(rows.count("the same, styled by the target window itself (no fit)"), 0u);
  EXPECT_EQ(rows.count("the transfer network, content's timing and path (no fit)"), 0u)
      << "no transfer net in the bundle, so no row for it";
  for (const char* fitted : {"target's h", "content's h", "content's h, bounce free",
                             "content's h, within-stride free", "content's h, all free"}) {
    const auto [before, after] = rows.at(fitted);
    EXPECT_LT(after, 0.97 * before) << fitted << "\n" << table;
  }
  EXPECT_LE(rows.at("content's h, all free").second, rows.at("content's h").second + 1e-6) << table;
}

}  // namespace
}  // namespace motionstyle
