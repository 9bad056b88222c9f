#include "core/train/style_takes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/motion/bvh.h"
#include "test_support.h"

namespace motionstyle {
namespace {

namespace fs = std::filesystem;

// Dataset 1's naming over sample clips: angry's walk (the real take), a run and a side-step
// (other samples renamed), its backward walk (angry's held-out take, split_of) and a bow cut
// to 1 s.
std::string make_angry_layout() {
  const fs::path root = fs::path(testing::scratch_dir()) / "style_takes_layout";
  fs::remove_all(root);
  fs::create_directories(root / "data");
  const auto copy = [&](const std::string& sample, const std::string& name) {
    fs::copy_file(testing::sample_path(sample), root / "data" / (name + ".bvh"));
  };
  copy("dataset-1_walk_angry_001", "dataset-1_walk_angry_001");
  copy("dataset-2_run_active_003", "dataset-1_run_angry_001");
  copy("dataset-2_walk-turn-left_exhausted_004", "dataset-1_walk-left_angry_001");
  copy("dataset-2_walk_elderly_002", "dataset-1_walk-back_angry_001");
  Clip bow = testing::load_sample("dataset-2_wave-both-hands_feminine_005");
  bow.frames = 30;
  bow.values.resize(static_cast<size_t>(bow.frames) * bow.stride());
  EXPECT_TRUE(write_bvh_file((root / "data" / "dataset-1_bow_angry_001.bvh").string(), bow).ok());
  return root.string();
}

TEST(StyleTakes, WritesTheMiddleOfEachTrainingTakeButTheBundledOne) {
  auto index = index_dataset(make_angry_layout());
  ASSERT_TRUE(index.ok()) << index.message();
  ASSERT_EQ(split_of("dataset-1_walk-back_angry_001"), Split::kValidation);
  const fs::path out = fs::path(testing::scratch_dir()) / "style_takes_out";
  fs::remove_all(out);
  auto written = write_style_takes(index.value(), {"angry"}, {"dataset-1_walk_angry_001"}, out.string(), {});
  ASSERT_TRUE(written.ok()) << written.message();
  // The run and the side-step; not the bundled walk, the held-out backward walk or the 1 s bow.
  ASSERT_EQ(written.value().size(), 2u);
  EXPECT_TRUE(fs::exists(out / "angry" / "run.bvh"));
  EXPECT_TRUE(fs::exists(out / "angry" / "walk-left.bvh"));
  EXPECT_FALSE(fs::exists(out / "angry" / "walk.bvh"));
  EXPECT_FALSE(fs::exists(out / "angry" / "walk-back.bvh"));
  EXPECT_FALSE(fs::exists(out / "angry" / "bow.bvh"));

  // 3 s from the middle, each value within the decimals' rounding of the source's.
  const Clip source = testing::load_sample("dataset-2_run_active_003");
  auto take = read_bvh_file((out / "angry" / "run.bvh").string());
  ASSERT_TRUE(take.ok()) << take.message();
  ASSERT_EQ(take.value().frames, std::min(90, source.frames));
  const int first = (source.frames - take.value().frames) / 2;
  double largest = 0;
  for (int f = 0; f < take.value().frames; ++f) {
    for (int c = 0; c < source.stride(); ++c) largest = std::max(largest, std::fabs(take.value().frame(f)[c] - source.frame(first + f)[c]));
  }
  EXPECT_LE(largest, 0.0051);
}

TEST(StyleTakes, AStyleTheDataLacksIsNamed) {
  auto index = index_dataset(make_angry_layout());
  ASSERT_TRUE(index.ok()) << index.message();
  auto written = write_style_takes(index.value(), {"furious"}, {}, (fs::path(testing::scratch_dir()) / "none").string(), {});
  ASSERT_FALSE(written.ok());
  EXPECT_NE(written.message().find("'furious'"), std::string::npos) << written.message();
}

}  // namespace
}  // namespace motionstyle
