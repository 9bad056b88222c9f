// `motionstyle transfer | edit-contacts | metrics --server` against the real server.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

#include "client_process.h"
#include "server/server_process.h"

namespace motionstyle::testing {
namespace {

ServerProcess& shared_server() {
  static ServerProcess server({"--workers", "1"});
  return server;
}

std::string server_url() { return "http://127.0.0.1:" + std::to_string(shared_server().port()); }

TEST(RemoteCommands, TransferWritesTheRestyledClipOnTheContentsSkeleton) {
  const std::string dir = scratch_dir();
  const std::string out = dir + "/remote_transfer.bvh";
  ASSERT_EQ(run_client({"transfer", "--content", sample_path("dataset-2_walk_normal_001"), "--style-name", "elderly",
                        "--contact-weight", "0.5", "-o", out, "--server", server_url()},
                       dir + "/o", dir + "/e"), 0)
      << read_text(dir + "/e");
  auto clip = parse_bvh(read_text(out));
  ASSERT_TRUE(clip.ok()) << clip.message();
  const Clip content = load_sample("dataset-2_walk_normal_001");
  EXPECT_EQ(clip.value().frames, content.frames);
  EXPECT_EQ(clip.value().skeleton->joint_count(), content.skeleton->joint_count());
  EXPECT_NE(read_text(dir + "/e").find("touch-downs"), std::string::npos);
}

TEST(RemoteCommands, ServerErrorsAreShownWithANonZeroExit) {
  const std::string dir = scratch_dir();
  EXPECT_EQ(run_client({"transfer", "--content", sample_path("dataset-2_walk_normal_001"), "--style-name", "grumpy",
                        "-o", dir + "/never.bvh", "--server", server_url()},
                       dir + "/o", dir + "/e"), 1);
  EXPECT_NE(read_text(dir + "/e").find("422 unknown_style: unknown style name 'grumpy'"), std::string::npos)
      << read_text(dir + "/e");
  EXPECT_FALSE(std::filesystem::exists(dir + "/never.bvh"));

  const std::string broken = dir + "/broken.bvh";
  std::ofstream(broken) << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n";
  EXPECT_EQ(run_client({"project", "--motion", broken, "-o", dir + "/never.bvh", "--server", server_url()}, dir + "/o",
                       dir + "/e"), 1);
  EXPECT_NE(read_text(dir + "/e").find("422 unusable_motion: motion.bvh: line 5"), std::string::npos) << read_text(dir + "/e");
}

TEST(RemoteCommands, StylesListsThePaletteOnTheServerAndInProcessAlike) {
  const std::string dir = scratch_dir();
  ASSERT_EQ(run_client({"styles", "--server", server_url()}, dir + "/remote", dir + "/e"), 0) << read_text(dir + "/e");
  ASSERT_EQ(run_client({"styles", "--local", "--models", source_path("models/default")}, dir + "/local", dir + "/e"), 0) << read_text(dir + "/e");
  const std::string listed = read_text(dir + "/remote");
  EXPECT_EQ(listed, read_text(dir + "/local"));
  EXPECT_EQ(std::count(listed.begin(), listed.end(), '\n'), 20);
  EXPECT_NE(listed.find("elderly"), std::string::npos);
  EXPECT_NE(listed.find("learnt"), std::string::npos);
  EXPECT_NE(listed.find("angry"), std::string::npos);
  EXPECT_NE(listed.find("by example"), std::string::npos);
  ASSERT_EQ(run_client({"styles", "--json", "--server", server_url()}, dir + "/json", dir + "/e"), 0);
  EXPECT_EQ(nlohmann::json::parse(read_text(dir + "/json"))["styles"].size(), 20u);
}

TEST(RemoteCommands, WithoutAServerOrLocalItSaysWhatToGive) {
  const std::string dir = scratch_dir();
  unsetenv("MOTIONSTYLE_SERVER");
  EXPECT_EQ(run_client({"project", "--motion", sample_path("dataset-2_walk_normal_001"), "-o", dir + "/x.bvh"}, dir + "/o",
                       dir + "/e"), 1);
  EXPECT_NE(read_text(dir + "/e").find("give --server URL"), std::string::npos) << read_text(dir + "/e");
}

TEST(RemoteCommands, SwapLegsAndMetricsRunOnTheServer) {
  const std::string dir = scratch_dir();
  const std::string edited = dir + "/swapped.bvh";
  ASSERT_EQ(run_client({"edit-contacts", "--motion", sample_path("dataset-2_walk_normal_001"), "--swap-legs",
                        "--iterations", "30", "-o", edited, "--server", server_url()},
                       dir + "/o", dir + "/e"), 0)
      << read_text(dir + "/e");
  EXPECT_NE(read_text(dir + "/e").find("contacts matching the request"), std::string::npos);
  ASSERT_EQ(run_client({"metrics", "--motion", edited, "--reference", sample_path("dataset-2_walk_normal_001"), "--server",
                        server_url()},
                       dir + "/metrics.json", dir + "/e"), 0)
      << read_text(dir + "/e");
  const nlohmann::json report = nlohmann::json::parse(read_text(dir + "/metrics.json"));
  EXPECT_EQ(report["contacts_against"], "reference");
  EXPECT_EQ(report["frames"], 273);
  EXPECT_TRUE(report.contains("trajectory_xz_cm"));
  EXPECT_TRUE(report["style"]["scores"].contains("elderly"));
}

TEST(RemoteCommands, AStyleMixOfNamesAndClipsRunsOnTheServerAndInProcessAlike) {
  const std::string dir = scratch_dir();
  const std::string mix = sample_path("dataset-2_walk_youthful_007") + ":0.5,feminine:0.5";
  const std::vector<std::string> transfer = {"transfer", "--content", sample_path("dataset-2_walk_normal_001"),
                                             "--style-mix", mix};
  std::vector<std::string> remote = transfer, local = transfer;
  remote.insert(remote.end(), {"-o", dir + "/mix_remote.bvh", "--server", server_url()});
  // One intra-op thread, as each of the server's workers has: the fit toward the style clip
  // (posture_refinement.h) carries float rounding on through its steps, and another thread
  // count's answer differs by up to 2 degrees.
  local.insert(local.end(), {"-o", dir + "/mix_local.bvh", "--local", "--threads", "1", "--models",
                             source_path("models/default")});
  ASSERT_EQ(run_client(remote, dir + "/o", dir + "/e"), 0) << read_text(dir + "/e");
  ASSERT_EQ(run_client(local, dir + "/o", dir + "/e"), 0) << read_text(dir + "/e");
  auto a = parse_bvh(read_text(dir + "/mix_remote.bvh")), b = parse_bvh(read_text(dir + "/mix_local.bvh"));
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a.value().values.size(), b.value().values.size());
  double largest = 0;
  for (size_t i = 0; i < a.value().values.size(); ++i) {
    largest = std::max(largest, std::fabs(a.value().values[i] - b.value().values[i]));
  }
  EXPECT_LT(largest, 1e-2);  // The same engine; the BVH text carries 6 decimals.

  ASSERT_EQ(run_client({"interpolate", "--content", sample_path("dataset-2_walk_normal_001"), "--style-mix",
                        "elderly:1,feminine:3", "--steps", "2", "--out-dir", dir + "/mix_sweep", "--server", server_url()},
                       dir + "/o", dir + "/e"), 0)
      << read_text(dir + "/e");
  EXPECT_TRUE(parse_bvh(read_text(dir + "/mix_sweep/step_01.bvh")).ok());

  EXPECT_EQ(run_client({"transfer", "--content", sample_path("dataset-2_walk_normal_001"), "--style-mix",
                        "elderly:0.5,feminine", "-o", dir + "/never.bvh", "--server", server_url()},
                       dir + "/o", dir + "/e"), 2);
  EXPECT_NE(read_text(dir + "/e").find("'feminine' is not NAME:WEIGHT"), std::string::npos) << read_text(dir + "/e");
  EXPECT_EQ(run_client({"transfer", "--content", sample_path("dataset-2_walk_normal_001"), "--style-mix",
                        "elderly:0.5,feminine:-1", "-o", dir + "/never.bvh", "--server", server_url()},
                       dir + "/o", dir + "/e"), 1);
  EXPECT_NE(read_text(dir + "/e").find("400 invalid_field"), std::string::npos) << read_text(dir + "/e");
}

TEST(LocalCommands, TransferAndMetricsRunInProcessOnTheBundledModel) {
  const std::string dir = scratch_dir();
  const std::string out = dir + "/local_transfer.bvh";
  ASSERT_EQ(run_client({"transfer", "--content", sample_path("dataset-2_walk_normal_001"), "--style-name", "elderly",
                        "-o", out, "--local", "--models", source_path("models/default")},
                       dir + "/o", dir + "/e"), 0)
      << read_text(dir + "/e");
  ASSERT_TRUE(parse_bvh(read_text(out)).ok());
  ASSERT_EQ(run_client({"metrics", "--motion", out, "--local", "--models", source_path("models/default")},
                       dir + "/local_metrics.json", dir + "/e"), 0)
      << read_text(dir + "/e");
  const nlohmann::json report = nlohmann::json::parse(read_text(dir + "/local_metrics.json"));
  EXPECT_EQ(report["contacts_against"], "hip_velocity");
  EXPECT_GT(report["contact_precision"].get<double>(), 0.5);
}

}  // namespace
}  // namespace motionstyle::testing
