#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/nn/model_options.h"
#include "core/nn/hip_path.h"
#include "core/train/transfer_trainer.h"
#include "test_support.h"

namespace motionstyle {
namespace {

namespace fs = std::filesystem;

TEST(ProjectHipPath, IntegratesStraightAndTurningPaths) {
  // 2 cm forward per frame: (0, 2), (0, 4), ...
  torch::Tensor straight = torch::zeros({1, 5, 4});
  straight.select(2, 2).fill_(2.0);
  const torch::Tensor path = nn::project_hip_path(straight);
  EXPECT_NEAR(path[0][4][1].item<float>(), 10.0f, 1e-5);
  EXPECT_NEAR(path[0][4][0].item<float>(), 0.0f, 1e-5);
  // Turning left by pi/2 on the first frame: forward becomes +x.
  torch::Tensor turned = straight.clone();
  turned[0][0][3] = static_cast<float>(M_PI / 2);
  const torch::Tensor p = nn::project_hip_path(turned);
  EXPECT_NEAR(p[0][4][0].item<float>(), 10.0f, 1e-4);
  EXPECT_NEAR(p[0][4][1].item<float>(), 0.0f, 1e-4);
}

TEST(TransferNet, MixingCodesInterpolatesEachFactorAlone) {
  nn::TransferNet net;
  net->eval();
  torch::NoGradGuard no_grad;
  const torch::Tensor a = torch::randn({1, 60, 252}), b = torch::randn({1, 60, 252});
  const torch::Tensor ha = torch::randn({1, 60, 4}), hb = torch::randn({1, 60, 4});
  const torch::Tensor pa = torch::rand({1, 60, 2}), pb = torch::rand({1, 60, 2});
  const nn::TransferCodes ca{net->encode_style(a), net->encode_contact_timing(pa, ha), net->encode_trajectory(ha)};
  const nn::TransferCodes cb{net->encode_style(b), net->encode_contact_timing(pb, hb), net->encode_trajectory(hb)};
  EXPECT_EQ(ca.contact_timing.sizes(), (std::vector<int64_t>{1, 64, 15}));
  const nn::TransferCodes half = nn::mix_codes(ca, cb, 0.5, 0.0, 1.0);
  EXPECT_TRUE(torch::allclose(half.style, (ca.style + cb.style) / 2, 1e-5, 1e-6));
  EXPECT_TRUE(torch::equal(half.contact_timing, ca.contact_timing));
  EXPECT_TRUE(torch::allclose(half.trajectory, cb.trajectory));
  const nn::TransferOutput out = net->decode(half, 60);
  EXPECT_EQ(out.hip.sizes(), (std::vector<int64_t>{1, 60, 4}));
  EXPECT_EQ(out.latent.sizes(), (std::vector<int64_t>{1, 4, 32}));
}

TEST(Training, TransferNetLossFallsAgainstFrozenModels) {
  // A tiny frozen bundle built from the sample clips' statistics.
  const fs::path root = fs::path(motionstyle::testing::scratch_dir()) / "motionstyle_transfer";
  fs::remove_all(root);
  fs::create_directories(root / "layout" / "data");
  for (const std::string& name : testing::sample_names()) {
    fs::copy_file(testing::sample_path(name), root / "layout" / "data" / (name + ".bvh"));
  }
  auto cache = build_feature_cache(index_bandai_namco((root / "layout").string()).value(), 2).value();
  cache.clips[0].split = Split::kValidation;
  cache.clips[5].split = Split::kValidation;
  const TrainingSet data(std::move(cache), 60);
  nn::ContactNet contact;
  nn::ManifoldOptions mo;
  mo.model_dim = 32;
  mo.feedforward = 64;
  mo.encoder_layers = 1;
  mo.decoder_layers = 1;
  nn::Manifold manifold(mo);
  nn::StyleClassifierOptions so;
  so.styles = static_cast<int64_t>(data.cache().styles.size());
  nn::StyleClassifier classifier(so);
  const std::string models = (root / "models").string();
  fs::create_directories(models);
  ASSERT_TRUE(nn::save_checkpoint(models + "/contact_net.ckpt", checkpoint_info_for(data, "contact_net", nn::to_json(contact->options())), *contact).ok());
  ASSERT_TRUE(nn::save_checkpoint(models + "/manifold.ckpt", checkpoint_info_for(data, "manifold", nn::to_json(mo)), *manifold).ok());
  ASSERT_TRUE(nn::save_checkpoint(models + "/style_classifier.ckpt", checkpoint_info_for(data, "style_classifier", nn::to_json(so)), *classifier).ok());
  auto frozen = nn::ModelBundle::Load(models);
  ASSERT_TRUE(frozen.ok()) << frozen.message();

  nn::TransferNetOptions to;
  to.model_dim = 32;
  to.feedforward = 64;
  to.layers = 1;
  to.style_dim = 32;
  to.code_channels = 16;
  TrainerOptions o;
  o.work_dir = (root / "work").string();
  o.out_dir = models;
  o.steps = 30;
  o.batch = 8;
  o.log_every = 5;
  o.learning_rate = 2e-3;
  auto trainer = make_transfer_net_trainer(to, frozen.value());
  auto metrics = run_training(*trainer, data, o);
  ASSERT_TRUE(metrics.ok()) << metrics.message();
  EXPECT_NE(metrics.value().find("style_accuracy"), std::string::npos);

  std::ifstream csv(o.work_dir + "/transfer_net_loss.csv");
  std::vector<double> totals;
  for (std::string line; std::getline(csv, line);) {
    const size_t at = line.find("total=") + 6;
    totals.push_back(std::stod(line.substr(at, line.find(',', at) - at)));
  }
  ASSERT_EQ(totals.size(), 6u);
  EXPECT_LT(totals.back() + totals[4], totals[0] + totals[1]);
  // The manifold stayed frozen, and the bundle now includes the transfer net.
  auto reloaded = nn::ModelBundle::Load(models);
  ASSERT_TRUE(reloaded.ok()) << reloaded.message();
  EXPECT_FALSE(reloaded.value()->transfer_net().is_empty());
  for (const auto& p : frozen.value()->manifold()->named_parameters()) {
    EXPECT_TRUE(torch::equal(p.value(), reloaded.value()->manifold()->named_parameters()[p.key()])) << p.key();
  }
}

}  // namespace
}  // namespace motionstyle
