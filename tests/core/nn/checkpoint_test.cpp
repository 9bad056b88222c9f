#include "core/nn/checkpoint.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/nn/contact_net.h"
#include "core/nn/manifold.h"
#include "core/nn/model_options.h"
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
