#include "core/nn/checkpoint.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/nn/contact_net.h"
#include "core/nn/manifold.h"
#include "core/nn/model_options.h"
#include "core/nn/transfer_net.h"
#include "checkpoint_fixtures.h"
#include "test_support.h"

namespace motionstyle::nn {
namespace {

namespace fs = std::filesystem;

CheckpointInfo small_info(const std::string& tag, const std::string& hyper_parameters) {
  CheckpointInfo info = testing::checkpoint_info(tag, hyper_parameters, 0.5f, 2.f);
  info.hip_scale = {1, 2, 3, 0.1f};
  info.styles = {"elderly", "normal"};
  info.steps = 42;
  info.training = R"({"wall_seconds": 1.5})";
  return info;
}

std::string temp(const std::string& name) { return (fs::path(motionstyle::testing::scratch_dir()) / name).string(); }

TEST(Checkpoint, RoundTripIsBitExact) {
  torch::manual_seed(3);
  ContactNet net;
  const std::string path = temp("contact.ckpt");
  ASSERT_TRUE(save_checkpoint(path, small_info("contact_net", to_json(net->options())), *net).ok());

  auto info = read_checkpoint_info(path);
  ASSERT_TRUE(info.ok()) << info.message();
  EXPECT_EQ(info.value().tag, "contact_net");
  EXPECT_EQ(info.value().steps, 42);
  EXPECT_EQ(info.value().hip_scale, (std::vector<float>{1, 2, 3, 0.1f}));
  EXPECT_EQ(info.value().features.std()[7], 2.f);
  EXPECT_EQ(info.value().joints, feature_joint_names());

  torch::manual_seed(99);  // Different initial weights.
  ContactNet loaded(contact_net_options_from_json(info.value().hyper_parameters).value());
  ASSERT_TRUE(load_checkpoint_weights(path, "contact_net", *loaded).ok());
  const auto a = net->named_parameters();
  const auto b = loaded->named_parameters();
  ASSERT_EQ(a.size(), b.size());
  for (const auto& item : a) EXPECT_TRUE(torch::equal(item.value(), b[item.key()])) << item.key();
  const torch::Tensor hip = torch::randn({2, 60, 4});
  EXPECT_TRUE(torch::equal(net->forward(hip), loaded->forward(hip)));
}

TransferNetOptions tiny_transfer_net(bool style_to_output) {
  TransferNetOptions o;
  o.feature_dim = 12;
  o.style_dim = 8;
  o.code_channels = 8;
  o.model_dim = 16;
  o.heads = 2;
  o.layers = 1;
  o.feedforward = 16;
  o.latent_dim = 4;
  o.max_frames = 32;
  o.style_to_output = style_to_output;
  return o;
}

TransferOutput decode_once(TransferNet& net) {
  torch::manual_seed(5);
  net->eval();
  const torch::Tensor features = torch::randn({2, 32, 12}), hip = torch::randn({2, 32, 4});
  const TransferCodes codes{net->encode_style(features),
                            net->encode_contact_timing(torch::rand({2, 32, 2}), hip),
                            net->encode_trajectory(hip)};
  return net->decode(codes, 32);
}

TEST(Checkpoint, AModelWithNewPartsStartsFromASmallerOnesFileWhereThatOneWas) {
  torch::manual_seed(3);
  TransferNet plain(tiny_transfer_net(false));
  const std::string path = temp("plain_transfer.ckpt");
  ASSERT_TRUE(save_checkpoint(path, small_info("transfer_net", to_json(plain->options())), *plain).ok());

  torch::manual_seed(99);
  TransferNet larger(tiny_transfer_net(true));
  auto missing = load_checkpoint_weights_into_larger(path, "transfer_net", *larger);
  ASSERT_TRUE(missing.ok()) << missing.message();
  EXPECT_EQ(missing.value(), (std::vector<std::string>{"style_to_output.weight", "style_to_output.bias",
                                                       "style_to_latent.weight", "style_to_latent.bias"}));
  // The new layers start at zero, so the larger model decodes exactly what the file's did.
  const TransferOutput before = decode_once(plain), after = decode_once(larger);
  EXPECT_TRUE(torch::allclose(before.hip, after.hip, 1e-6, 1e-6));
  EXPECT_TRUE(torch::allclose(before.latent, after.latent, 1e-6, 1e-6));
  // ... and once trained they do reach the output.
  {
    torch::NoGradGuard no_grad;
    for (auto& p : larger->named_parameters()) {
      if (p.key().rfind("style_to_", 0) == 0) p.value().normal_(0.0, 0.1);
    }
  }
  const TransferOutput changed = decode_once(larger);
  EXPECT_FALSE(torch::allclose(before.hip, changed.hip, 1e-3, 1e-3));
  EXPECT_FALSE(torch::allclose(before.latent, changed.latent, 1e-3, 1e-3));

  // The other way is another model: the file has tensors the smaller one lacks.
  const std::string larger_path = temp("larger_transfer.ckpt");
  ASSERT_TRUE(save_checkpoint(larger_path, small_info("transfer_net", to_json(larger->options())), *larger).ok());
  TransferNet smaller(tiny_transfer_net(false));
  auto refused = load_checkpoint_weights_into_larger(larger_path, "transfer_net", *smaller);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.message().find("style_to_output is in the file but not in the model"), std::string::npos)
      << refused.message();
  // And the options round-trip, with files from before the option read as without it.
  EXPECT_TRUE(transfer_net_options_from_json(to_json(larger->options())).value().style_to_output);
  auto old = nlohmann::json::parse(to_json(plain->options()));
  old.erase("style_to_output");
  EXPECT_FALSE(transfer_net_options_from_json(old.dump()).value().style_to_output);
}

TEST(Checkpoint, RejectsMissingForeignTruncatedCorruptAndOldFiles) {
  ContactNet net;
  const std::string good = temp("good.ckpt");
  ASSERT_TRUE(save_checkpoint(good, small_info("contact_net", to_json(net->options())), *net).ok());
  const auto expect_message = [](const Status& s, const std::string& fragment) {
    EXPECT_FALSE(s.ok());
    EXPECT_NE(s.message().find(fragment), std::string::npos) << s.message();
  };
  expect_message(read_checkpoint_info(temp("absent.ckpt")).status(), "cannot open");

  std::ofstream(temp("foreign.ckpt")) << "PK\x03\x04 this is a zip";
  expect_message(read_checkpoint_info(temp("foreign.ckpt")).status(), "not a motionstyle model file");

  const auto size = fs::file_size(good);
  fs::copy_file(good, temp("short.ckpt"), fs::copy_options::overwrite_existing);
  fs::resize_file(temp("short.ckpt"), size - 100);
  expect_message(read_checkpoint_info(temp("short.ckpt")).status(), "truncated");

  fs::copy_file(good, temp("flipped.ckpt"), fs::copy_options::overwrite_existing);
  {
    std::fstream f(temp("flipped.ckpt"), std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(size - 200));
    f.put('\x5a');
  }
  expect_message(read_checkpoint_info(temp("flipped.ckpt")).status(), "checksum");

  fs::copy_file(good, temp("old.ckpt"), fs::copy_options::overwrite_existing);
  {
    std::fstream f(temp("old.ckpt"), std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(8);
    const uint32_t version = 0;
    f.write(reinterpret_cast<const char*>(&version), sizeof version);
  }
  expect_message(read_checkpoint_info(temp("old.ckpt")).status(), "format version 0");

  Manifold manifold;
  expect_message(load_checkpoint_weights(good, "manifold", *manifold), "holds a contact_net model");

  ContactNetOptions other;
  other.hidden = 32;
  ContactNet smaller(other);
  expect_message(load_checkpoint_weights(good, "contact_net", *smaller), "do not fit");
}

}  // namespace
}  // namespace motionstyle::nn
