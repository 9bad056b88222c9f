#include "client/batch_runner.h"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>

#include "client_process.h"
#include "core/motion/bvh.h"
#include "core/motion/gltf.h"
#include "core/motion/up_axis.h"
#include "fake_server.h"
#include "server/server_process.h"

namespace motionstyle::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A real clip as every fake server's answer, so that outputs are real BVH files.
json canned_transfer_answer() {
  return {{"motion", {{"bvh", read_text(sample_path("dataset-2_walk_normal_001"))}}}, {"contacts", json::array()}};
}

// A manifest of `count` jobs over the sample clips, written beside `dir`.
std::string write_manifest(const std::string& dir, int count) {
  fs::create_directories(dir);
  const std::string path = dir + "/manifest.csv";
  std::ofstream out(path);
  out << "content,style,output,style_weight\n";
  const char* styles[] = {"elderly", "feminine", "exhausted", "youthful"};
  for (int i = 0; i < count; ++i) {
    out << sample_path(sample_names()[i % 4]) << "," << styles[i % 4] << ",shot" << i / 4 << "/job" << i << ".bvh,"
        << (i % 2 ? 1.0 : 0.5) << "\n";
  }
  return path;
}

BatchOptions options_for(const std::vector<std::string>& servers, const std::string& out_dir) {
  BatchOptions o;
  o.servers = servers;
  o.out_dir = out_dir;
  o.progress = ProgressStyle::kNone;
  o.retry = {5, 0.01, 0.05};
  return o;
}

TEST(Batch, RetriesOverloadedAnswersHonouringRetryAfter) {
  std::atomic<int> calls{0};
  FakeServer server([&](const httplib::Request&, httplib::Response& res) {
    if (calls++ < 2) {
      res.status = 503;
      res.set_header("Retry-After", "0.2");
      res.set_content(R"({"error": {"code": "overloaded", "message": "busy"}})", "application/json");
      return;
    }
    res.set_content(canned_transfer_answer().dump(), "application/json");
  });
  const std::string dir = scratch_dir() + "/batch_retry";
  auto jobs = read_batch_manifest(write_manifest(dir, 1));
  ASSERT_TRUE(jobs.ok()) << jobs.message();
  const auto start = std::chrono::steady_clock::now();
  const BatchSummary summary = run_batch_jobs(jobs.value(), options_for({server.url()}, dir + "/out"));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(summary.count("done"), 1) << summary.jobs[0].error;
  EXPECT_EQ(summary.jobs[0].attempts, 3);
  EXPECT_GE(seconds, 0.4);  // Two waits of the server's 0.2 s, although the backoff alone is 0.01-0.05 s.
  EXPECT_TRUE(parse_bvh(read_text(dir + "/out/shot0/job0.bvh")).ok());
}

TEST(Batch, SpreadsJobsOverServersAndGoesAroundOneThatIsDown) {
  std::atomic<int> a_calls{0}, b_calls{0};
  FakeServer a([&](const httplib::Request&, httplib::Response& res) {
    ++a_calls;
    res.set_content(canned_transfer_answer().dump(), "application/json");
  });
  FakeServer b([&](const httplib::Request&, httplib::Response& res) {
    ++b_calls;
    res.set_content(canned_transfer_answer().dump(), "application/json");
  });
  const std::string dir = scratch_dir() + "/batch_spread";
  auto jobs = read_batch_manifest(write_manifest(dir, 8));
  ASSERT_TRUE(jobs.ok());
  // Port 1 on loopback refuses connections: that server is "down".
  BatchOptions options = options_for({a.url(), "http://127.0.0.1:1", b.url()}, dir + "/out");
  options.concurrency = 3;
  const BatchSummary summary = run_batch_jobs(jobs.value(), options);
  EXPECT_EQ(summary.count("done"), 8);
  EXPECT_GT(a_calls.load(), 0);
  EXPECT_GT(b_calls.load(), 0);
  EXPECT_EQ(a_calls + b_calls, 8);
}

TEST(Batch, AFailedJobIsReportedWithTheServersMessageAndTheOthersStillRun) {
  FakeServer server([&](const httplib::Request& req, httplib::Response& res) {
    if (req.body.find("feminine") != std::string::npos) {
      res.status = 422;
      res.set_content(R"({"error": {"code": "unusable_motion", "message": "content.bvh: line 3: bad"}})", "application/json");
      return;
    }
    res.set_content(canned_transfer_answer().dump(), "application/json");
  });
  const std::string dir = scratch_dir() + "/batch_failure";
  auto jobs = read_batch_manifest(write_manifest(dir, 4));
  ASSERT_TRUE(jobs.ok());
  const BatchSummary summary = run_batch_jobs(jobs.value(), options_for({server.url()}, dir + "/out"));
  EXPECT_EQ(summary.count("done"), 3);
  ASSERT_EQ(summary.count("failed"), 1);
  const json report = summary.to_json(options_for({server.url()}, dir + "/out"));
  EXPECT_EQ(report["failures"][0]["row"], 2);
  EXPECT_EQ(report["failures"][0]["error"], server.url() + " answered 422 unusable_motion: content.bvh: line 3: bad");
  EXPECT_EQ(summary.jobs[1].attempts, 1);  // A 422 is not retried.
}

TEST(Batch, RangeRunsOnlyThoseRows) {
  FakeServer server([&](const httplib::Request&, httplib::Response& res) {
    res.set_content(canned_transfer_answer().dump(), "application/json");
  });
  const std::string dir = scratch_dir() + "/batch_range";
  auto jobs = read_batch_manifest(write_manifest(dir, 8));
  ASSERT_TRUE(jobs.ok());
  BatchOptions options = options_for({server.url()}, dir + "/out");
  options.first_row = 3;
  options.last_row = 5;
  const BatchSummary summary = run_batch_jobs(jobs.value(), options);
  EXPECT_EQ(summary.count("done"), 3);
  for (int i = 0; i < 8; ++i) {
    const bool exists = fs::exists(dir + "/out/shot" + std::to_string(i / 4) + "/job" + std::to_string(i) + ".bvh");
    EXPECT_EQ(exists, i >= 2 && i <= 4) << "row " << i + 1;
  }
}

// Counts the finished outputs under `dir`, failing on any that is not a whole BVH file.
int finished_outputs(const std::string& dir) {
  int count = 0;
  if (!fs::exists(dir)) return 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file() || name[0] == '.') continue;
    auto clip = parse_bvh(read_text(entry.path().string()));
    EXPECT_TRUE(clip.ok()) << name << ": " << clip.message();
    ++count;
  }
  return count;
}

TEST(Batch, AKilledRunResumesWithExactlyTheMissingJobs) {
  ServerProcess server({"--workers", "1"});
  const std::string dir = scratch_dir() + "/batch_resume";
  const std::string manifest = write_manifest(dir, 12);
  const std::string out = dir + "/out";
  const std::vector<std::string> args = {"batch", manifest, "--out-dir", out, "--server",
                                         "http://127.0.0.1:" + std::to_string(server.port()), "--concurrency", "1",
                                         "--progress", "lines"};
  const pid_t first = start_client(args, dir + "/first.json", dir + "/first.log");
  // Kill it once a few outputs are written, while the next one is in flight.
  while (finished_outputs(out) < 3) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  kill(first, SIGKILL);
  EXPECT_EQ(wait_client(first), -1);
  const int done_before = finished_outputs(out);  // Whole files only: checked inside.
  ASSERT_LT(done_before, 12) << "the first run finished before it was killed";

  ASSERT_EQ(run_client(args, dir + "/second.json", dir + "/second.log"), 0) << read_text(dir + "/second.log");
  const json summary = json::parse(read_text(dir + "/second.json"));
  EXPECT_EQ(summary["skipped"], done_before);
  EXPECT_EQ(summary["done"], 12 - done_before);
  EXPECT_EQ(summary["failed"], 0);
  EXPECT_EQ(finished_outputs(out), 12);
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    EXPECT_NE(entry.path().filename().string()[0], '.') << "a temporary file was left: " << entry.path();
  }
}

TEST(Batch, GltfAndZUpClipsGoByExtensionAndComeBackInTheirForm) {
  ServerProcess server({"--workers", "2"});
  const std::string dir = scratch_dir() + "/batch_gltf";
  fs::create_directories(dir);
  const std::string blender = source_path("tests/data/blender/");
  std::ofstream(dir + "/m.csv") << "content,style,output\n"
                                << blender << "walk.glb,elderly,walk_elderly.glb\n"
                                << blender << "walk_z_up.bvh,feminine,walk_feminine.bvh\n"
                                << sample_path("dataset-2_run_active_003") << ",exhausted,run_exhausted.glb\n";
  const std::string out = dir + "/out";
  ASSERT_EQ(run_client({"batch", dir + "/m.csv", "--out-dir", out, "--server",
                        "http://127.0.0.1:" + std::to_string(server.port()), "--progress", "none"},
                       dir + "/summary.json", dir + "/log"),
            0)
      << read_text(dir + "/log");
  // The GLB answer is a copy of Blender's file (its mesh is still there); the BVH one is Z-up;
  // the BVH content asked for as .glb is a new GLB holding its skeleton.
  const std::string copy = read_text(out + "/walk_elderly.glb");
  auto glb = parse_gltf(copy);
  ASSERT_TRUE(glb.ok()) << glb.message();
  EXPECT_NE(copy.find("\"meshes\""), std::string::npos);
  auto bvh = parse_bvh(read_text(out + "/walk_feminine.bvh"));
  ASSERT_TRUE(bvh.ok()) << bvh.message();
  EXPECT_EQ(detect_up_axis(bvh.value()).value(), UpAxis::kZ);
  auto made = parse_gltf(read_text(out + "/run_exhausted.glb"));
  ASSERT_TRUE(made.ok()) << made.message();
  EXPECT_EQ(made.value().clip.skeleton->joint_count(), 22);
}

TEST(Batch, RejectsAManifestWhoseOutputLeavesTheFolder) {
  const std::string dir = scratch_dir() + "/batch_escape";
  fs::create_directories(dir);
  std::ofstream(dir + "/m.csv") << "content,style,output\nc.bvh,elderly,../../etc/x.bvh\n";
  EXPECT_EQ(run_client({"batch", dir + "/m.csv", "--out-dir", dir + "/out"}, dir + "/o", dir + "/e"), 2);
  EXPECT_NE(read_text(dir + "/e").find("row 1: output '../../etc/x.bvh' contains '..'"), std::string::npos)
      << read_text(dir + "/e");
}

}  // namespace
}  // namespace motionstyle::testing
