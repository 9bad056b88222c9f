#include "core/motion/gltf.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/motion/kinematics.h"
#include "core/motion/text_file.h"
#include "test_support.h"

namespace motionstyle {
namespace {

// Blender 3.4's glTF exports of dataset-2_walk_normal_001 (scripts/blender/make_fixtures.py):
// the armature, its animation and a mesh skinned to it.
std::string blender_file(const std::string& name) {
  auto text = read_text_file(testing::source_path("tests/data/blender/" + name));
  EXPECT_TRUE(text.ok()) << text.message();
  return text.value();
}

// Largest distance between same-named joints over the frames both clips have (cm).
double largest_difference(const Clip& a, const Clip& b, double b_scale = 1.0) {
  const GlobalPoses pa = forward_kinematics(a), pb = forward_kinematics(b);
  double worst = 0;
  for (int j = 0; j < a.skeleton->joint_count(); ++j) {
    const int k = b.skeleton->find(a.skeleton->joint(j).name);
    EXPECT_GE(k, 0) << a.skeleton->joint(j).name;
    if (k < 0) continue;
    for (int f = 0; f < std::min(a.frames, b.frames); ++f) {
      worst = std::max(worst, length(pa.position(f, j) - pb.position(f, k) * b_scale));
    }
  }
  return worst;
}

nlohmann::json glb_json(const std::string& glb) {
  uint32_t length = 0;
  std::memcpy(&length, glb.data() + 12, 4);
  return nlohmann::json::parse(glb.substr(20, length));
}

TEST(Gltf, ReadsBlendersGlbAsTheCapturedMotion) {
  const std::string bytes = blender_file("walk.glb");
  ASSERT_TRUE(is_glb(bytes));
  auto read = parse_gltf(bytes);
  ASSERT_TRUE(read.ok()) << read.message();
  const Clip& clip = read.value().clip;
  const Clip original = testing::load_sample("dataset-2_walk_normal_001");
  EXPECT_EQ(clip.skeleton->joint_count(), 22);
  EXPECT_EQ(clip.frames, original.frames);
  EXPECT_NEAR(clip.fps(), 24.0, 1e-9);  // Blender's scene rate; the import did not change it.
  // Blender stores floats: every joint within 0.01 cm of the capture on every frame.
  EXPECT_LT(largest_difference(original, clip), 0.01);
  EXPECT_TRUE(source_is_binary(*read.value().source));
}

TEST(Gltf, ReadsAnEmbeddedGltfLikeTheGlb) {
  auto glb = parse_gltf(blender_file("walk.glb"));
  auto gltf = parse_gltf(blender_file("walk_embedded.gltf"));
  ASSERT_TRUE(gltf.ok()) << gltf.message();
  EXPECT_FALSE(source_is_binary(*gltf.value().source));
  EXPECT_LT(largest_difference(glb.value().clip, gltf.value().clip), 1e-9);
}

TEST(Gltf, AnswerGoesBackIntoACopyWithEverythingElseUntouched) {
  const std::string bytes = blender_file("walk.glb");
  const GltfClip read = parse_gltf(bytes).value();
  // A changed motion: the clip lifted 10 units on every root position.
  Clip answer = read.clip;
  for (int f = 0; f < answer.frames; ++f) answer.frame(f)[1] += 10;
  auto written = write_gltf_answer(*read.source, answer);
  ASSERT_TRUE(written.ok()) << written.message();
  ASSERT_TRUE(is_glb(written.value()));
  auto again = parse_gltf(written.value());
  ASSERT_TRUE(again.ok()) << again.message();
  EXPECT_LT(largest_difference(answer, again.value().clip), 1e-3);

  const nlohmann::json before = glb_json(bytes), after = glb_json(written.value());
  for (const char* part : {"meshes", "materials", "skins", "nodes", "scenes"}) EXPECT_EQ(before[part], after[part]) << part;
  ASSERT_EQ(after["animations"].size(), before["animations"].size());
  EXPECT_EQ(after["animations"][0]["name"], before["animations"][0]["name"]);
  // The original accessors are where they were: the mesh still reads its own data.
  for (size_t i = 0; i < before["accessors"].size(); ++i) EXPECT_EQ(before["accessors"][i], after["accessors"][i]);
}

TEST(Gltf, AnswerToAGltfIsAGltfWithADataUri) {
  const GltfClip read = parse_gltf(blender_file("walk_embedded.gltf")).value();
  auto written = write_gltf_answer(*read.source, read.clip);
  ASSERT_TRUE(written.ok()) << written.message();
  EXPECT_FALSE(is_glb(written.value()));
  const nlohmann::json document = nlohmann::json::parse(written.value());
  EXPECT_EQ(document["buffers"].back()["uri"].get<std::string>().rfind("data:application/octet-stream;base64,", 0), 0u);
  auto again = parse_gltf(written.value());
  ASSERT_TRUE(again.ok()) << again.message();
  EXPECT_LT(largest_difference(read.clip, again.value().clip), 1e-3);
}

TEST(Gltf, ANewGlbHoldsABvhClipInMetres) {
  const Clip original = testing::load_sample("dataset-2_run_active_003");
  const std::string glb = format_glb(original);
  auto read = parse_gltf(glb);
  ASSERT_TRUE(read.ok()) << read.message();
  EXPECT_EQ(read.value().clip.frames, original.frames);
  EXPECT_NEAR(read.value().clip.fps(), 30.0, 1e-9);
  EXPECT_LT(largest_difference(original, read.value().clip, 100.0), 0.01);
}

TEST(Gltf, RefusesWhatItCannotRestyleWithTheReason) {
  auto skinless = parse_gltf(blender_file("walk_skinless.glb"));
  ASSERT_FALSE(skinless.ok());
  EXPECT_NE(skinless.message().find("no skin"), std::string::npos) << skinless.message();

  const std::string bytes = blender_file("walk.glb");
  auto cut = parse_gltf(bytes.substr(0, bytes.size() / 2));
  ASSERT_FALSE(cut.ok());
  EXPECT_NE(cut.message().find("GLB"), std::string::npos) << cut.message();

  auto not_gltf = parse_gltf("{\"asset\": {\"version\": \"1.0\"}}");
  EXPECT_FALSE(not_gltf.ok());
  auto garbage = parse_gltf("not json at all");
  ASSERT_FALSE(garbage.ok());
  EXPECT_NE(garbage.message().find("JSON"), std::string::npos) << garbage.message();

  // A .gltf that points at a file on the server's disk is refused, not read.
  nlohmann::json external = nlohmann::json::parse(blender_file("walk_embedded.gltf"));
  external["buffers"][0]["uri"] = "/etc/hostname";
  auto refused = parse_gltf(external.dump());
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.message().find("external file"), std::string::npos) << refused.message();

  // An accessor that runs past its buffer.
  external = nlohmann::json::parse(blender_file("walk_embedded.gltf"));
  for (auto& accessor : external["accessors"]) accessor["count"] = 1000000;
  EXPECT_FALSE(parse_gltf(external.dump()).ok());
}

}  // namespace
}  // namespace motionstyle
