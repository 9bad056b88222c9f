#include "core/nn/model_bundle.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/nn/model_options.h"
#include "checkpoint_fixtures.h"
#include "test_support.h"

namespace motionstyle::nn {
namespace {

namespace fs = std::filesystem;

CheckpointInfo info_for(const std::string& tag, const std::string& hyper_parameters) {
  return testing::checkpoint_info(tag, hyper_parameters);
}

// A bundle of small untrained models, written to a fresh folder.
std::string write_bundle(const std::string& name) {
  const fs::path dir = fs::path(motionstyle::testing::scratch_dir()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  ContactNet contact;
  ManifoldOptions mo;
  mo.model_dim = 32;
  mo.feedforward = 64;
  Manifold manifold(mo);
  StyleClassifierOptions so;
  so.styles = 2;
  StyleClassifier classifier(so);
  EXPECT_TRUE(save_checkpoint((dir / "contact_net.ckpt").string(), info_for("contact_net", to_json(contact->options())), *contact).ok());
  EXPECT_TRUE(save_checkpoint((dir / "manifold.ckpt").string(), info_for("manifold", to_json(mo)), *manifold).ok());
  EXPECT_TRUE(save_checkpoint((dir / "style_classifier.ckpt").string(), info_for("style_classifier", to_json(so)), *classifier).ok());
  return dir.string();
}

TEST(ModelBundle, LoadsModelsThatFitTogether) {
  auto bundle = ModelBundle::Load(write_bundle("bundle_ok"));
  ASSERT_TRUE(bundle.ok()) << bundle.message();
  EXPECT_EQ(bundle.value()->styles(), (std::vector<std::string>{"a", "b"}));
  EXPECT_FALSE(bundle.value()->manifold()->is_training());
  torch::InferenceMode guard;
  const torch::Tensor out = bundle.value()->manifold()->decode(torch::zeros({1, 60, 4}), torch::zeros({1, 4, 32}));
  EXPECT_EQ(out.sizes(), (std::vector<int64_t>{1, 60, 252}));
}

TEST(ModelBundle, NamesTheFileThatIsMissingOrDoesNotFit) {
  const std::string dir = write_bundle("bundle_bad");
  fs::remove(fs::path(dir) / "style_classifier.ckpt");
  auto missing = ModelBundle::Load(dir);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.message().find("style_classifier.ckpt"), std::string::npos) << missing.message();

  StyleClassifierOptions so;
  so.styles = 2;
  StyleClassifier classifier(so);
  CheckpointInfo other = info_for("style_classifier", to_json(so));
  other.data_hash = "fedcba9876543210";
  ASSERT_TRUE(save_checkpoint((fs::path(dir) / "style_classifier.ckpt").string(), other, *classifier).ok());
  auto foreign = ModelBundle::Load(dir);
  ASSERT_FALSE(foreign.ok());
  EXPECT_NE(foreign.message().find("different training data"), std::string::npos) << foreign.message();

  fs::copy_file(fs::path(dir) / "contact_net.ckpt", fs::path(dir) / "manifold.ckpt",
                fs::copy_options::overwrite_existing);
  auto swapped = ModelBundle::Load(dir);
  ASSERT_FALSE(swapped.ok());
  EXPECT_NE(swapped.message().find("holds a contact_net model, not a manifold"), std::string::npos)
      << swapped.message();
}

}  // namespace
}  // namespace motionstyle::nn
