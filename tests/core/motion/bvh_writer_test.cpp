#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <filesystem>

#include "core/motion/bvh.h"
#include "test_support.h"

namespace motionstyle {
namespace {

// Channel values equal within `tolerance` and the same hierarchy, offsets and layout.
void expect_same_clip(const Clip& a, const Clip& b, double tolerance, const std::string& what) {
  ASSERT_EQ(a.frames, b.frames) << what;
  EXPECT_NEAR(a.frame_time, b.frame_time, 1e-9) << what;
  ASSERT_EQ(a.skeleton->joint_count(), b.skeleton->joint_count()) << what;
  for (int j = 0; j < a.skeleton->joint_count(); ++j) {
    const auto& ja = a.skeleton->joint(j);
    const auto& jb = b.skeleton->joint(j);
    ASSERT_EQ(ja.name, jb.name) << what;
    EXPECT_EQ(ja.parent, jb.parent) << what;
    EXPECT_EQ(ja.channels, jb.channels) << what;
    EXPECT_NEAR(length(ja.offset - jb.offset), 0.0, 1e-6) << what << " " << ja.name;
    EXPECT_EQ(ja.end_site.has_value(), jb.end_site.has_value()) << what;
  }
  double worst = 0;
  for (size_t i = 0; i < a.values.size(); ++i) {
    worst = std::max(worst, std::fabs(a.values[i] - b.values[i]));
  }
  EXPECT_LE(worst, tolerance) << what;
}

TEST(BvhWriter, SampleClipsRoundTrip) {
  for (const std::string& name : testing::sample_names()) {
    const Clip clip = testing::load_sample(name);
    auto again = parse_bvh(format_bvh(clip));
    ASSERT_TRUE(again.ok()) << again.message();
    expect_same_clip(clip, again.value(), 1e-4, name);
  }
}

TEST(BvhWriter, PosesRoundTripToTheSameRotations) {
  for (const std::string& name : testing::sample_names()) {
    const Clip clip = testing::load_sample(name);
    const PoseSequence poses = decode_poses(clip);
    const PoseSequence again =
        decode_poses(encode_poses(clip.skeleton, poses, clip.frame(0)));
    for (size_t i = 0; i < poses.rotations.size(); ++i) {
      ASSERT_LT(angle_between(poses.rotations[i], again.rotations[i]), 1e-7) << name;
      ASSERT_LT(length(poses.translations[i] - again.translations[i]), 1e-9) << name;
    }
  }
}

TEST(BvhWriter, PosesRoundTripToTheSameChannelValuesAwayFromGimbalLock) {
  // Channels -> quaternions -> Euler angles gives back the file's own angles, up to whole turns
  // where the file itself jumps by 360 degrees and the encoder keeps the curve smooth. (Near
  // gimbal lock the file's curves jump and the encoder may keep the other solution.)
  const Clip clip = testing::load_sample("dataset-2_walk_normal_001");
  const Clip encoded = encode_poses(clip.skeleton, decode_poses(clip), clip.frame(0));
  double worst = 0;
  for (size_t i = 0; i < clip.values.size(); ++i) {
    const double d = std::fabs(clip.values[i] - encoded.values[i]);
    worst = std::max(worst, std::fabs(d - 360.0 * std::round(d / 360.0)));
  }
  EXPECT_LE(worst, 1e-4);
}

TEST(BvhWriter, WritesFileAtomically) {
  const Clip clip = testing::load_sample("dataset-2_run_active_003");
  const std::string path = motionstyle::testing::scratch_dir() + "/motionstyle_writer_test.bvh";
  ASSERT_TRUE(write_bvh_file(path, clip).ok());
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  auto back = read_bvh_file(path);
  ASSERT_TRUE(back.ok()) << back.message();
  expect_same_clip(clip, back.value(), 1e-4, path);
  std::filesystem::remove(path);
  EXPECT_FALSE(write_bvh_file("/nonexistent-dir/x.bvh", clip).ok());
}

// Every clip of the training data, when it is unpacked (scripts/test.sh does so).
TEST(BvhWriter, TrainingDataRoundTrips) {
  const char* dir = std::getenv("MOTIONSTYLE_DATA_DIR");
  if (!dir) GTEST_SKIP() << "MOTIONSTYLE_DATA_DIR is not set";
  const std::filesystem::path data = std::filesystem::path(dir) / "data";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(data)) {
    if (entry.path().extension() != ".bvh") continue;
    auto clip = read_bvh_file(entry.path().string());
    ASSERT_TRUE(clip.ok()) << clip.message();
    auto again = parse_bvh(format_bvh(clip.value()));
    ASSERT_TRUE(again.ok()) << again.message();
    expect_same_clip(clip.value(), again.value(), 1e-4, entry.path().filename().string());
    ++count;
  }
  EXPECT_GT(count, 2000);
}

}  // namespace
}  // namespace motionstyle
