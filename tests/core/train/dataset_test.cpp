#include "core/train/dataset.h"

#include <gtest/gtest.h>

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
