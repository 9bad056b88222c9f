#include "core/train/dataset.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "test_support.h"

namespace motionstyle {
namespace {

namespace fs = std::filesystem;

// A Bandai-Namco style folder holding the sample clips.
std::string make_layout() {
  const fs::path root = fs::path(motionstyle::testing::scratch_dir()) / "motionstyle_layout";
  fs::remove_all(root);
  fs::create_directories(root / "data");
  for (const std::string& name : testing::sample_names()) {
    fs::copy_file(testing::sample_path(name), root / "data" / (name + ".bvh"));
  }
  return root.string();
}

TEST(DatasetIndex, ReadsTheBandaiNamcoLayout) {
  auto index = index_bandai_namco(make_layout());
  ASSERT_TRUE(index.ok()) << index.message();
  const DatasetIndex& d = index.value();
  EXPECT_EQ(d.clips.size(), testing::sample_names().size());
  EXPECT_EQ(d.clips[0].name, "dataset-2_raise-up-left-hand_masculine_001");
  EXPECT_EQ(d.clips[0].content, "raise-up-left-hand");
  EXPECT_EQ(d.clips[0].style, "masculine");
  EXPECT_EQ(d.styles, (std::vector<std::string>{"active", "elderly", "exhausted", "feminine",
                                                "masculine", "normal", "youthful"}));
  EXPECT_EQ(d.style_index("elderly"), 1);
  EXPECT_EQ(d.style_index("angry"), -1);
}

// A second capture set's folder: the samples renamed into dataset 1's naming, `styles` of
// them (in sample order) relabelled.
std::string make_second_layout(const std::vector<std::pair<std::string, std::string>>& renames) {
  const fs::path root = fs::path(motionstyle::testing::scratch_dir()) / "motionstyle_layout_1";
  fs::remove_all(root);
  fs::create_directories(root / "data");
  for (const auto& [sample, name] : renames) fs::copy_file(testing::sample_path(sample), root / "data" / (name + ".bvh"));
  return root.string();
}

TEST(DatasetIndex, SeveralSourcesKeepEachSetsStylesApart) {
  const std::string second = make_second_layout({{"dataset-2_walk_normal_001", "dataset-1_walk_angry_001"},
                                                 {"dataset-2_walk_elderly_002", "dataset-1_walk_normal_001"},
                                                 {"dataset-2_run_active_003", "dataset-1_run_active_001"}});
  auto index = index_dataset(make_layout() + "," + second);
  ASSERT_TRUE(index.ok()) << index.message();
  const DatasetIndex& d = index.value();
  EXPECT_EQ(d.clips.size(), testing::sample_names().size() + 3);
  // Dataset 1's own style stays as named; the two that dataset 2 has too are dataset 1's own.
  EXPECT_GE(d.style_index("angry"), 0);
  EXPECT_GE(d.style_index("normal-d1"), 0);
  EXPECT_GE(d.style_index("active-d1"), 0);
  EXPECT_GE(d.style_index("normal"), 0);
  EXPECT_EQ(d.style_index("angry-d1"), -1);
  const auto clip = std::find_if(d.clips.begin(), d.clips.end(),
                                 [](const ClipEntry& c) { return c.name == "dataset-1_walk_normal_001"; });
  ASSERT_NE(clip, d.clips.end());
  EXPECT_EQ(clip->style, "normal-d1");
  EXPECT_EQ(clip->content, "walk");  // Contents are shared: a walk is a walk.

  // A clip in two sources is refused, naming it.
  auto twice = index_dataset(make_layout() + "," + make_layout());
  ASSERT_FALSE(twice.ok());
  EXPECT_NE(twice.message().find("is in two sources"), std::string::npos);
}

TEST(DatasetIndex, EverySourceOfAListMayStartUnderHome) {
  // `--data ~/d2,~/d1`: the shell expands the first ~ alone.
  const std::string first = make_layout();
  const std::string second = make_second_layout({{"dataset-2_walk_normal_001", "dataset-1_walk_angry_001"}});
  const std::string home = testing::scratch_dir();
  const char* was = std::getenv("HOME");
  const std::string saved = was ? was : "";
  setenv("HOME", home.c_str(), 1);
  auto index = index_dataset("~/" + fs::relative(first, home).string() + ",~/" + fs::relative(second, home).string());
  if (was) setenv("HOME", saved.c_str(), 1);
  else unsetenv("HOME");
  ASSERT_TRUE(index.ok()) << index.message();
  EXPECT_EQ(index.value().clips.size(), testing::sample_names().size() + 1);
}

TEST(DatasetIndex, LeavesStylesOutByName) {
  auto index = index_bandai_namco(make_layout());
  ASSERT_TRUE(index.ok()) << index.message();
  const size_t elderly = std::count_if(index.value().clips.begin(), index.value().clips.end(),
                                       [](const ClipEntry& c) { return c.style == "elderly"; });
  ASSERT_GT(elderly, 0u);
  auto without = without_styles(index.value(), {"elderly", "youthful"});
  ASSERT_TRUE(without.ok()) << without.message();
  EXPECT_EQ(without.value().styles,
            (std::vector<std::string>{"active", "exhausted", "feminine", "masculine", "normal"}));
  for (const ClipEntry& clip : without.value().clips) {
    EXPECT_NE(clip.style, "elderly");
    EXPECT_NE(clip.style, "youthful");
  }
  EXPECT_LT(without.value().clips.size(), index.value().clips.size() - elderly + 1);
  auto unknown = without_styles(index.value(), {"angry"});
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.message().find("angry"), std::string::npos);
}

TEST(DatasetIndex, ReadsACsvManifestWithRelativePaths) {
  const fs::path dir = fs::path(motionstyle::testing::scratch_dir()) / "motionstyle_manifest";
  fs::create_directories(dir / "clips");
  fs::copy_file(testing::sample_path("dataset-2_walk_normal_001"), dir / "clips" / "a.bvh",
                fs::copy_options::overwrite_existing);
  {
    std::ofstream csv(dir / "manifest.csv");
    csv << "content,path,style,notes\n"
        << "walk,clips/a.bvh,proud,\"first, best\"\n"
        << "run," << (dir / "clips" / "a.bvh").string() << ",tired,\n";
  }
  std::ofstream(dir / "dupe.csv") << "path,style,content\nclips/a.bvh,x,y\nclips/a.bvh,x,y\n";
  std::ofstream(dir / "bad.csv") << "file,style\nclips/a.bvh,x\n";

  auto index = index_manifest((dir / "manifest.csv").string());
  ASSERT_FALSE(index.ok());  // Both rows name a clip "a".
  EXPECT_NE(index.message().find("listed twice"), std::string::npos);

  std::ofstream(dir / "manifest.csv") << "content,path,style,notes\n"
                                      << "walk,clips/a.bvh,proud,\"first, best\"\n";
  index = index_dataset((dir / "manifest.csv").string());
  ASSERT_TRUE(index.ok()) << index.message();
  EXPECT_EQ(index.value().clips[0].path, (dir / "clips" / "a.bvh").string());
  EXPECT_EQ(index.value().clips[0].style, "proud");

  EXPECT_NE(index_manifest((dir / "bad.csv").string()).message().find("line 1"),
            std::string::npos);
  EXPECT_FALSE(index_manifest((dir / "missing.csv").string()).ok());
}

TEST(Split, IsFixedByNameAndHoldsOutAboutATenth) {
  EXPECT_EQ(split_of("dataset-2_walk_normal_001"), split_of("dataset-2_walk_normal_001"));
  int validation = 0;
  for (int i = 0; i < 2000; ++i) {
    validation += split_of("dataset-2_walk_normal_" + std::to_string(i)) == Split::kValidation;
  }
  EXPECT_GT(validation, 150);
  EXPECT_LT(validation, 250);
}

TEST(Split, DatasetOneHoldsOutOneLocomotionTakePerStyle) {
  const std::vector<std::string> styles = {"active", "angry", "childish", "chimpira", "feminine", "happy", "masculinity",
                                           "musical", "normal", "old", "proud", "sad", "tired"};
  const std::vector<std::string> contents = {"walk", "walk-back", "walk-left", "run", "dash", "bow", "bye", "guide"};
  for (const std::string& style : styles) {
    int held_out = 0;
    for (const std::string& content : contents) {
      const Split split = split_of("dataset-1_" + content + "_" + style + "_001");
      if (split == Split::kValidation) {
        ++held_out;
        EXPECT_TRUE(content.rfind("walk", 0) == 0 || content == "run" || content == "dash") << content;
      }
    }
    EXPECT_EQ(held_out, 1) << style;
  }
  // Dataset 2's split is as it was.
  EXPECT_EQ(split_of("dataset-2_walk_normal_001"), split_of("dataset-2_walk_normal_001"));
  int validation = 0;
  for (int i = 1; i < 400; ++i) validation += split_of("dataset-2_walk_normal_" + std::to_string(i)) == Split::kValidation;
  EXPECT_NEAR(validation, 40, 15);
}

TEST(DatasetHash, ChangesWithTheData) {
  DatasetIndex a = index_bandai_namco(make_layout()).value();
  DatasetIndex b = a;
  b.clips.pop_back();
  EXPECT_EQ(dataset_hash(a), dataset_hash(a));
  EXPECT_NE(dataset_hash(a), dataset_hash(b));
  EXPECT_EQ(dataset_hash(a).size(), 16u);
}

}  // namespace
}  // namespace motionstyle
