#include "core/train/feature_cache.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "test_support.h"

namespace motionstyle {
namespace {

namespace fs = std::filesystem;

DatasetIndex sample_index() {
  const fs::path root = fs::path(motionstyle::testing::scratch_dir()) / "motionstyle_cache_layout";
  fs::remove_all(root);
  fs::create_directories(root / "data");
  for (const std::string& name : testing::sample_names()) {
    fs::copy_file(testing::sample_path(name), root / "data" / (name + ".bvh"));
  }
  return index_bandai_namco(root.string()).value();
}

TEST(FeatureCache, BuildsSavesAndLoadsBitExact) {
  const DatasetIndex index = sample_index();
  int progress_calls = 0;
  auto cache = build_feature_cache(index, 2, [&](int, int) { ++progress_calls; });
  ASSERT_TRUE(cache.ok()) << cache.message();
  EXPECT_EQ(progress_calls, static_cast<int>(index.clips.size()));
  EXPECT_EQ(cache.value().clips.size(), index.clips.size());
  EXPECT_EQ(cache.value().mirror.partner.size(), 21u);
  const CachedClip& walk = cache.value().clips[2];
  EXPECT_EQ(walk.features.size(), static_cast<size_t>(walk.frames) * 252);

  const std::string path = (fs::path(motionstyle::testing::scratch_dir()) / "motionstyle.cache").string();
  ASSERT_TRUE(save_feature_cache(cache.value(), path).ok());
  auto loaded = load_feature_cache(path);
  ASSERT_TRUE(loaded.ok()) << loaded.message();
  EXPECT_EQ(loaded.value().data_hash, cache.value().data_hash);
  EXPECT_EQ(loaded.value().styles, cache.value().styles);
  ASSERT_EQ(loaded.value().clips.size(), cache.value().clips.size());
  for (size_t i = 0; i < cache.value().clips.size(); ++i) {
    const CachedClip& a = cache.value().clips[i];
    const CachedClip& b = loaded.value().clips[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.split, b.split);
    EXPECT_EQ(a.features, b.features);
    EXPECT_EQ(a.hip, b.hip);
    EXPECT_EQ(a.contacts, b.contacts);
  }
  EXPECT_EQ(loaded.value().mirror.partner, cache.value().mirror.partner);
}

TEST(FeatureCache, RejectsForeignTruncatedAndOtherVersionFiles) {
  const std::string dir = motionstyle::testing::scratch_dir() + "/";
  EXPECT_NE(load_feature_cache(dir + "no-such.cache").message().find("cannot open"),
            std::string::npos);
  std::ofstream(dir + "foreign.cache") << "HIERARCHY\nROOT x\n";
  EXPECT_NE(load_feature_cache(dir + "foreign.cache").message().find("not a motionstyle"),
            std::string::npos);

  auto cache = build_feature_cache(sample_index(), 1);
  ASSERT_TRUE(cache.ok());
  const std::string good = dir + "good.cache";
  ASSERT_TRUE(save_feature_cache(cache.value(), good).ok());
  const auto size = fs::file_size(good);
  fs::copy_file(good, dir + "short.cache", fs::copy_options::overwrite_existing);
  fs::resize_file(dir + "short.cache", size / 2);
  EXPECT_NE(load_feature_cache(dir + "short.cache").message().find("truncated"),
            std::string::npos);

  fs::copy_file(good, dir + "v9.cache", fs::copy_options::overwrite_existing);
  {
    std::fstream f(dir + "v9.cache", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(8);
    const uint32_t version = 9;
    f.write(reinterpret_cast<const char*>(&version), sizeof version);
  }
  EXPECT_NE(load_feature_cache(dir + "v9.cache").message().find("version 9"), std::string::npos);
}

TEST(FeatureCache, NamesTheClipThatFailsToRead) {
  DatasetIndex index = sample_index();
  const std::string broken = (fs::path(motionstyle::testing::scratch_dir()) / "broken.bvh").string();
  std::ofstream(broken) << "HIERARCHY\nROOT a\n{\n";
  index.clips[3].path = broken;
  auto cache = build_feature_cache(index, 2);
  ASSERT_FALSE(cache.ok());
  EXPECT_NE(cache.message().find("broken.bvh"), std::string::npos) << cache.message();
}

}  // namespace
}  // namespace motionstyle
