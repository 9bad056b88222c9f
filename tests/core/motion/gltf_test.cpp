#include "core/motion/gltf.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>

#include "core/motion/kinematics.h"
#include "core/motion/rig_presets.h"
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

// ---- Files as the tools that ship animation libraries write them (scripts/blender/make_rig_fixtures.py).

std::string rig_file(const std::string& name) {
  auto text = read_text_file(testing::source_path("tests/data/gltf_rigs/" + name));
  EXPECT_TRUE(text.ok()) << text.message();
  return text.value();
}

// Frames [first, first + count) of a sample clip: what the fixtures were made from.
Clip excerpt(const std::string& sample, int first, int count) {
  Clip clip = testing::load_sample(sample);
  clip.values.assign(clip.frame(first), clip.frame(first + count));
  clip.frames = count;
  return clip;
}

// Largest distance (cm) between each capture joint and the Mixamo-named joint of `mixamo` (a clip
// in metres), over the frames both have.
double largest_difference_as_mixamo(const Clip& capture, const Clip& mixamo, const std::string& prefix) {
  const auto& presets = rig_presets();
  const auto preset = std::find_if(presets.begin(), presets.end(), [](const RigPreset& p) { return p.name == "mixamo"; });
  const GlobalPoses pa = forward_kinematics(capture), pb = forward_kinematics(mixamo);
  double worst = 0;
  for (const auto& [model, rig] : preset->model_to_rig) {
    const int a = capture.skeleton->find(model), b = mixamo.skeleton->find(prefix + rig);
    EXPECT_GE(b, 0) << prefix + rig;
    if (a < 0 || b < 0) continue;
    for (int f = 0; f < std::min(capture.frames, mixamo.frames); ++f) {
      worst = std::max(worst, length(pa.position(f, a) - pb.position(f, b) * 100.0));
    }
  }
  return worst;
}

// The GLB `glb` with its JSON replaced by `document` (the BIN chunk as it was).
std::string with_json(const std::string& glb, const nlohmann::json& document) {
  uint32_t length = 0;
  std::memcpy(&length, glb.data() + 12, 4);
  std::string text = document.dump();
  while (text.size() % 4) text += ' ';
  const std::string bin = glb.substr(20 + length);
  std::string out = glb.substr(0, 12) + std::string(8, '\0') + text + bin;
  const uint32_t total = static_cast<uint32_t>(out.size()), text_length = static_cast<uint32_t>(text.size());
  const uint32_t json_chunk = 0x4E4F534A;
  std::memcpy(out.data() + 8, &total, 4);
  std::memcpy(out.data() + 12, &text_length, 4);
  std::memcpy(out.data() + 16, &json_chunk, 4);
  return out;
}

// The bytes of buffer view `view` of a GLB's BIN chunk.
std::string view_bytes(const std::string& glb, int view) {
  const nlohmann::json document = glb_json(glb);
  uint32_t length = 0;
  std::memcpy(&length, glb.data() + 12, 4);
  const nlohmann::json& v = document["bufferViews"][view];
  return glb.substr(20 + length + 8 + v.value("byteOffset", 0), v["byteLength"].get<size_t>());
}

TEST(GltfNodeTree, ReadsAnAnimatedNodeTreeWithoutASkinAsTheRig) {
  auto read = parse_gltf(rig_file("walk_node_tree.glb"));
  ASSERT_TRUE(read.ok()) << read.message();
  const Clip& clip = read.value().clip;
  // The animated Armature node and the bones under it; the static RootNode above only places them.
  EXPECT_EQ(clip.skeleton->joint(0).name, "Armature");
  EXPECT_EQ(clip.skeleton->joint_count(), 22);
  EXPECT_LT(clip.skeleton->find("RootNode"), 0);
  EXPECT_EQ(clip.frames, 46);
  EXPECT_NEAR(clip.fps(), 30.0, 1e-9);
  // The capture, through RootNode's 0.01 and Armature's 100: every joint within 0.01 cm.
  EXPECT_LT(largest_difference_as_mixamo(excerpt("dataset-2_walk_normal_001", 60, 46), clip, ""), 0.01);
  auto rig = match_rig(*clip.skeleton);
  ASSERT_TRUE(rig.ok()) << rig.message();
  EXPECT_EQ(rig.value().rig, "mixamo");

  const GltfContents& contents = source_contents(*read.value().source);
  EXPECT_EQ(contents.skeleton, "the node tree \"Armature\" (no skin)");
  ASSERT_EQ(contents.animations.size(), 1u);
  EXPECT_EQ(contents.animations[0].name, "Walking");
  EXPECT_NEAR(contents.animations[0].duration, 1.5, 1e-6);
}

TEST(GltfNodeTree, AnswerGoesBackIntoTheNodesAndReadsAgain) {
  const std::string bytes = rig_file("walk_node_tree.glb");
  const GltfClip read = parse_gltf(bytes).value();
  Clip answer = read.clip;
  for (int f = 0; f < answer.frames; ++f) answer.frame(f)[1] += 0.1;  // 10 cm up, in metres.
  auto written = write_gltf_answer(*read.source, answer);
  ASSERT_TRUE(written.ok()) << written.message();
  auto again = parse_gltf(written.value());
  ASSERT_TRUE(again.ok()) << again.message();
  EXPECT_LT(largest_difference(answer, again.value().clip), 1e-5);
  const nlohmann::json before = glb_json(bytes), after = glb_json(written.value());
  EXPECT_EQ(before["nodes"], after["nodes"]);
  EXPECT_FALSE(after.contains("skins"));
}

// The GLB `glb` (one buffer, its BIN chunk) with every animation sampler keeping only the keys
// `keep` lists, as an exporter that thins keys writes it (Babylon.js: a 30 fps clip keyed every
// 0.1 s, and its last key where the clip ends). Each thinned accessor is appended to the BIN.
std::string with_keys_kept(const std::string& glb, const std::vector<int>& keep) {
  nlohmann::json document = glb_json(glb);
  uint32_t length = 0;
  std::memcpy(&length, glb.data() + 12, 4);
  std::string bin = glb.substr(20 + length + 8);
  std::map<int, int> thinned;  // Accessor -> its thinned copy.
  const auto thin = [&](int accessor) {
    if (thinned.count(accessor)) return thinned[accessor];
    nlohmann::json a = document["accessors"][accessor];
    const int components = a["type"] == "SCALAR" ? 1 : a["type"] == "VEC3" ? 3 : 4;
    const size_t from = document["bufferViews"][a["bufferView"].get<int>()].value("byteOffset", 0) + a.value("byteOffset", 0);
    const size_t offset = bin.size();
    for (const int k : keep) bin += bin.substr(from + static_cast<size_t>(k) * components * 4, components * 4);
    document["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bin.size() - offset}});
    a["bufferView"] = document["bufferViews"].size() - 1;
    a["count"] = keep.size();
    a.erase("byteOffset");
    a.erase("min");
    a.erase("max");
    document["accessors"].push_back(a);
    return thinned[accessor] = static_cast<int>(document["accessors"].size()) - 1;
  };
  for (auto& sampler : document["animations"][0]["samplers"]) {
    sampler["input"] = thin(sampler["input"].get<int>());
    sampler["output"] = thin(sampler["output"].get<int>());
  }
  document["buffers"][0]["byteLength"] = bin.size();
  std::string out = with_json(glb, document);
  std::memcpy(&length, out.data() + 12, 4);
  const uint32_t bin_length = static_cast<uint32_t>(bin.size()), total = static_cast<uint32_t>(20 + length + 8 + bin.size());
  out = out.substr(0, 20 + length + 4) + "BIN" + std::string(1, '\0') + bin;
  std::memcpy(out.data() + 20 + length, &bin_length, 4);
  std::memcpy(out.data() + 8, &total, 4);
  return out;
}

TEST(GltfNodeTree, KeysThinnedToATenthOfASecondAreReadAtTheRateTheyWereCutFrom) {
  const std::string bytes = rig_file("walk_node_tree.glb");
  const Clip whole = parse_gltf(bytes).value().clip;  // 46 frames at 30 fps.
  std::vector<int> keep;
  for (int k = 0; k < 44; k += 3) keep.push_back(k);
  keep.push_back(44);  // The last key a frame after the last tenth of a second.
  auto read = parse_gltf(with_keys_kept(bytes, keep));
  ASSERT_TRUE(read.ok()) << read.message();
  const Clip& clip = read.value().clip;
  // Read at 10 fps (the keys' usual spacing) it would end a frame early or late; at 30 fps every
  // key is a frame, and the frames between them are the keys' interpolation.
  EXPECT_NEAR(clip.fps(), 30.0, 1e-9);
  ASSERT_EQ(clip.frames, 45);
  for (const int k : keep) {
    Clip one = clip, original = whole;
    one.values.assign(clip.frame(k), clip.frame(k) + clip.stride());
    original.values.assign(whole.frame(k), whole.frame(k) + whole.stride());
    one.frames = original.frames = 1;
    EXPECT_LT(largest_difference(original, one), 1e-3) << "key " << k;
  }
}

TEST(GltfCompressedMesh, ReadsTheSkinOfAFileWhoseMeshIsDracoCompressed) {
  const std::string bytes = rig_file("walk_wave_draco.glb");
  const nlohmann::json document = glb_json(bytes);
  // The fixture is laid out as a Draco file: the mesh's accessors have no buffer view.
  ASSERT_EQ(document["extensionsRequired"], nlohmann::json({"KHR_draco_mesh_compression"}));
  ASSERT_FALSE(document["accessors"][document["meshes"][0]["primitives"][0]["indices"].get<int>()].contains("bufferView"));
  auto read = parse_gltf(bytes);
  ASSERT_TRUE(read.ok()) << read.message();
  EXPECT_EQ(read.value().clip.skeleton->joint_count(), 21);
  EXPECT_EQ(read.value().clip.frames, 46);
  EXPECT_LT(largest_difference_as_mixamo(excerpt("dataset-2_walk_normal_001", 60, 46), read.value().clip, "mixamorig:"), 0.01);
  const GltfContents& contents = source_contents(*read.value().source);
  EXPECT_EQ(contents.skeleton, "the skin \"Armature\"");
  EXPECT_EQ(contents.animation, 0);
  ASSERT_EQ(contents.animations.size(), 2u);
  EXPECT_EQ(contents.animations[1].name, "raise_hand");
  EXPECT_NEAR(contents.animations[1].duration, 1.0, 1e-6);
}

TEST(GltfCompressedMesh, AnswerKeepsTheDracoMeshAndTheExtensionDeclarations) {
  const std::string bytes = rig_file("walk_wave_draco.glb");
  const GltfClip read = parse_gltf(bytes).value();
  Clip answer = read.clip;
  for (int f = 0; f < answer.frames; ++f) answer.frame(f)[1] += 0.1;
  auto written = write_gltf_answer(*read.source, answer);
  ASSERT_TRUE(written.ok()) << written.message();
  const nlohmann::json before = glb_json(bytes), after = glb_json(written.value());
  for (const char* part : {"extensionsUsed", "extensionsRequired", "meshes", "skins", "nodes"}) {
    EXPECT_EQ(before[part], after[part]) << part;
  }
  for (size_t i = 0; i < before["accessors"].size(); ++i) EXPECT_EQ(before["accessors"][i], after["accessors"][i]) << i;
  const int draco_view = before["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["bufferView"];
  EXPECT_EQ(before["bufferViews"][draco_view], after["bufferViews"][draco_view]);
  EXPECT_EQ(view_bytes(bytes, draco_view), view_bytes(written.value(), draco_view));
  auto again = parse_gltf(written.value());
  ASSERT_TRUE(again.ok()) << again.message();
  EXPECT_LT(largest_difference(answer, again.value().clip), 1e-5);
}

TEST(GltfCompressedMesh, AMeshoptMeshWhoseFallbackBufferHoldsNothingDoesNotStopTheRead) {
  // gltfpack's layout: the mesh's views point at a fallback buffer without data, and their
  // EXT_meshopt_compression extension at the compressed bytes.
  const std::string bytes = rig_file("walk_wave_draco.glb");
  nlohmann::json document = glb_json(bytes);
  const int draco_view = document["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["bufferView"];
  const nlohmann::json compressed = document["bufferViews"][draco_view];
  document["buffers"].push_back({{"byteLength", 1 << 20}});
  document["bufferViews"].push_back(
      {{"buffer", 1}, {"byteLength", 12 * 168},
       {"extensions", {{"EXT_meshopt_compression", {{"buffer", 0}, {"byteOffset", compressed["byteOffset"]},
                                                     {"byteLength", 64}, {"byteStride", 12}, {"count", 168},
                                                     {"mode", "ATTRIBUTES"}}}}}});
  const int position = document["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
  document["accessors"][position]["bufferView"] = document["bufferViews"].size() - 1;
  document["meshes"][0]["primitives"][0].erase("extensions");
  document["extensionsUsed"] = {"EXT_meshopt_compression"};
  document["extensionsRequired"] = {"EXT_meshopt_compression"};
  const std::string meshopt = with_json(bytes, document);
  auto read = parse_gltf(meshopt);
  ASSERT_TRUE(read.ok()) << read.message();
  auto written = write_gltf_answer(*read.value().source, read.value().clip);
  ASSERT_TRUE(written.ok()) << written.message();
  EXPECT_EQ(glb_json(written.value())["buffers"][1], document["buffers"][1]);
  EXPECT_TRUE(parse_gltf(written.value()).ok());
}

TEST(GltfAnimations, ChoosesAnAnimationByNameOrByIndex) {
  const std::string bytes = rig_file("walk_wave_draco.glb");
  const Clip raise_hand = excerpt("dataset-2_raise-up-left-hand_masculine_001", 10, 31);
  for (const GltfAnimationChoice& choice : {GltfAnimationChoice{"raise_hand", -1}, GltfAnimationChoice{"", 1},
                                            GltfAnimationChoice{"1", -1}}) {  // "1": an index given as text.
    auto read = parse_gltf(bytes, {}, choice);
    ASSERT_TRUE(read.ok()) << read.message();
    EXPECT_EQ(source_contents(*read.value().source).animation, 1);
    EXPECT_EQ(read.value().clip.frames, 31);
    EXPECT_LT(largest_difference_as_mixamo(raise_hand, read.value().clip, "mixamorig:"), 0.01);
  }
  auto walk = parse_gltf(bytes, {}, {"walk", -1});
  ASSERT_TRUE(walk.ok()) << walk.message();
  EXPECT_EQ(walk.value().clip.frames, 46);
}

TEST(GltfAnimations, AnAnimationTheFileLacksIsRefusedNamingThoseItHas) {
  const std::string bytes = rig_file("walk_wave_draco.glb");
  for (const GltfAnimationChoice& choice : {GltfAnimationChoice{"run", -1}, GltfAnimationChoice{"", 2}}) {
    auto read = parse_gltf(bytes, {}, choice);
    ASSERT_FALSE(read.ok());
    EXPECT_EQ(read.status().code(), ErrorCode::kUnusableMotion);
    EXPECT_NE(read.message().find(choice.index < 0 ? "no animation \"run\"" : "no animation 2"), std::string::npos) << read.message();
    EXPECT_NE(read.message().find("0 \"walk\" (1.50 s), 1 \"raise_hand\" (1.00 s)"), std::string::npos) << read.message();
  }
}

TEST(GltfAnimations, AnswerReplacesTheChosenAnimationAlone) {
  const std::string bytes = rig_file("walk_wave_draco.glb");
  const GltfClip read = parse_gltf(bytes, {}, {"raise_hand", -1}).value();
  Clip answer = read.clip;
  for (int f = 0; f < answer.frames; ++f) answer.frame(f)[1] += 0.1;
  auto written = write_gltf_answer(*read.source, answer);
  ASSERT_TRUE(written.ok()) << written.message();
  const nlohmann::json before = glb_json(bytes), after = glb_json(written.value());
  ASSERT_EQ(after["animations"].size(), 2u);
  EXPECT_EQ(after["animations"][0], before["animations"][0]);  // The walk, as it was.
  EXPECT_NE(after["animations"][1], before["animations"][1]);
  EXPECT_EQ(after["animations"][1]["name"], "raise_hand");
  // Within it, the channels the answer does not set (Blender's scale keys) are kept.
  const auto scale_channels = [](const nlohmann::json& animation) {
    return std::count_if(animation["channels"].begin(), animation["channels"].end(),
                         [](const nlohmann::json& c) { return c["target"]["path"] == "scale"; });
  };
  EXPECT_EQ(scale_channels(after["animations"][1]), scale_channels(before["animations"][1]));
  EXPECT_GT(scale_channels(after["animations"][1]), 0);

  auto answered = parse_gltf(written.value(), {}, {"raise_hand", -1});
  ASSERT_TRUE(answered.ok()) << answered.message();
  EXPECT_LT(largest_difference(answer, answered.value().clip), 1e-5);
  auto walk_before = parse_gltf(bytes), walk_after = parse_gltf(written.value());
  ASSERT_TRUE(walk_after.ok()) << walk_after.message();
  EXPECT_EQ(walk_after.value().clip.values, walk_before.value().clip.values);
}

TEST(GltfAnimations, AnimationDataThatCannotBeReadIsRefusedSayingWhy) {
  const std::string bytes = rig_file("walk_wave_draco.glb");
  nlohmann::json document = glb_json(bytes);
  // The raise_hand's first output compressed away, as a meshopt or Draco accessor would be.
  const int output = document["animations"][1]["samplers"][0]["output"];
  document["accessors"][output].erase("bufferView");
  const std::string broken = with_json(bytes, document);
  ASSERT_TRUE(parse_gltf(broken).ok());  // The walk does not use it.
  auto read = parse_gltf(broken, {}, {"raise_hand", -1});
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.message().find("animation 1 \"raise_hand\": accessor " + std::to_string(output) + " has no buffer view"),
            std::string::npos) << read.message();
}

}  // namespace
}  // namespace motionstyle
