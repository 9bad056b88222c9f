// `motionstyle transfer | edit-contacts | metrics --server` against the real server.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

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
