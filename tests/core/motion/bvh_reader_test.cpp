#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/motion/bvh.h"
#include "core/motion/kinematics.h"
#include "test_support.h"

namespace motionstyle {
namespace {

// A two-joint rig with 6 and 3 channels, an End Site, and XYZ / YZX orders.
const char* kTinyBvh =
    "HIERARCHY\n"
    "ROOT Pelvis\n"
    "{\n"
    "  OFFSET 0 0 0\n"
    "  CHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation Zrotation\n"
    "  JOINT Thigh\n"
    "  {\n"
    "    OFFSET 0 -10 0\n"
    "    CHANNELS 3 Yrotation Zrotation Xrotation\n"
    "    End Site\n"
    "    {\n"
    "      OFFSET 0 -5 0\n"
    "    }\n"
    "  }\n"
    "}\n"
    "MOTION\n"
    "Frames: 2\n"
    "Frame Time: 0.0083333\n"
    "1 2 3 0 0 0 0 0 90\n"
    "1 2 3 0 0 90 0 0 0\n";

std::string with_line(int line, const std::string& replacement) {
  std::istringstream in(kTinyBvh);
  std::string out, text;
  for (int n = 1; std::getline(in, text); ++n) out += (n == line ? replacement : text) + "\n";
  return out;
}

void expect_error(const std::string& text, const std::string& fragment) {
  auto clip = parse_bvh(text);
  ASSERT_FALSE(clip.ok()) << "parsed although it should not: " << fragment;
  EXPECT_NE(clip.message().find(fragment), std::string::npos) << clip.message();
}

TEST(BvhReader, ReadsSampleClip) {
  const Clip clip = testing::load_sample("dataset-2_walk_normal_001");
  EXPECT_EQ(clip.frames, 273);
  EXPECT_NEAR(clip.fps(), 30.0, 1e-3);
  ASSERT_EQ(clip.skeleton->joint_count(), 22);
  EXPECT_EQ(clip.skeleton->channel_count(), 132);
  EXPECT_EQ(clip.skeleton->joint(0).name, "joint_Root");
  const int hips = clip.skeleton->find("Hips");
  ASSERT_GE(hips, 0);
  EXPECT_EQ(clip.skeleton->joint(hips).order, RotationOrder::kZXY);
  EXPECT_NEAR(clip.frame(0)[clip.skeleton->joint(hips).first_channel + 2], -543.347, 1e-9);
  EXPECT_TRUE(clip.skeleton->joint(clip.skeleton->find("Head")).end_site.has_value());
}

TEST(BvhReader, ReadsThreeChannelJointsEndSitesAndOrders) {
  auto clip = parse_bvh(kTinyBvh);
  ASSERT_TRUE(clip.ok()) << clip.message();
  const Skeleton& sk = *clip.value().skeleton;
  EXPECT_EQ(sk.joint(0).order, RotationOrder::kXYZ);
  EXPECT_EQ(sk.joint(1).order, RotationOrder::kYZX);
  EXPECT_FALSE(sk.joint(1).has_position_channels);
  ASSERT_TRUE(sk.joint(1).end_site.has_value());
  EXPECT_DOUBLE_EQ(sk.joint(1).end_site->y, -5);
  // Frame 1: the pelvis turned 90 degrees about z swings the thigh's (0,-10,0) to (10,0,0).
  const GlobalPoses g = forward_kinematics(clip.value());
  EXPECT_NEAR(length(g.position(0, 1) - Vec3{1, -8, 3}), 0.0, 1e-9);
  EXPECT_NEAR(length(g.position(1, 1) - Vec3{11, 2, 3}), 0.0, 1e-9);
}

TEST(BvhReader, AcceptsCrlfAndTrailingBlankLines) {
  std::string text;
  for (char c : std::string(kTinyBvh)) {
    if (c == '\n') text += '\r';
    text += c;
  }
  text += "\r\n\r\n";
  EXPECT_TRUE(parse_bvh(text).ok());
}

TEST(BvhReader, RejectsTruncatedFileNamingTheLine) {
  std::string text(kTinyBvh);
  text.resize(text.rfind("1 2 3 0 0 90"));
  expect_error(text, "the file ends after 1 of 2 frames");
  expect_error(std::string(kTinyBvh).substr(0, 60), "line ");
  expect_error("", "expected 'HIERARCHY'");
}

TEST(BvhReader, RejectsWrongChannelCount) {
  expect_error(with_line(19, "1 2 3 0 0 0 0 0"), "line 19: frame 0 has 8 values, expected 9");
  expect_error(with_line(20, "1 2 3 0 0 0 0 0 0 7"), "line 20: frame 1 has 10 values, expected 9");
  expect_error(with_line(5, "  CHANNELS 7 Xposition"), "line 5");
  expect_error(with_line(9, "    CHANNELS 2 Yrotation Zrotation"), "2 rotation channels");
  expect_error(with_line(9, "    CHANNELS 3 Yrotation Zrotation Wrotation"),
               "line 9: 'Wrotation' is not a channel name");
}

TEST(BvhReader, RejectsNonNumericAndNonFiniteValues) {
  expect_error(with_line(19, "1 2 x 0 0 0 0 0 90"), "line 19: 'x' is not a number");
  expect_error(with_line(19, "1 2 3 nan 0 0 0 0 90"), "line 19: 'nan' is not a finite number");
  expect_error(with_line(20, "1 2 3 0 inf 0 0 0 0"), "line 20: 'inf' is not a finite number");
  expect_error(with_line(19, "1 2 3 0 1e999 0 0 0 90"), "line 19");
  expect_error(with_line(19, "1 2 3 0 2.9e300 0 0 0 90"), "line 19: '2.9e300' is out of range");
  expect_error(with_line(4, "  OFFSET 0 zero 0"), "line 4: 'zero' is not a number");
}

TEST(BvhReader, RejectsFrameCountMismatch) {
  expect_error(std::string(kTinyBvh) + "1 2 3 0 0 0 0 0 0\n", "line 21: more frames than the 2");
  expect_error(with_line(17, "Frames: -3"), "line 17");
  expect_error(with_line(17, "Frames: 2.5"), "line 17");
  expect_error(with_line(18, "Frame Time: 0"), "line 18");
}

TEST(BvhReader, RejectsAbsurdSizes) {
  expect_error(with_line(17, "Frames: 72001"), "more than the limit of 72000");
  std::string many = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 0\n";
  for (int i = 1; i <= 1024; ++i) {
    many += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 0 0\nCHANNELS 0\n";
  }
  expect_error(many, "more than 1024 joints");
}

TEST(BvhReader, RejectsBrokenHierarchy) {
  expect_error(with_line(6, "  JOINT Pelvis"), "used twice");
  expect_error(with_line(2, "ROOT {"), "line 2: expected a joint name");
  expect_error(with_line(16, "MOTIONS"), "line 16: expected ROOT or MOTION");
  expect_error(with_line(14, "  OFFSET 0 0 0"), "line 14");
}

// The fuzzer's minimised corpus (fuzz/corpus/bvh_reader, 10 minutes of libFuzzer) and the
// inputs that once broke the reader (tests/data/bvh_fuzz_regressions) must each parse into a
// clip that writes back, or fail with the line and the reason.
TEST(BvhReader, SurvivesTheFuzzCorpusAndRegressions) {
  int count = 0;
  for (const char* dir : {"fuzz/corpus/bvh_reader", "tests/data/bvh_fuzz_regressions"}) {
    for (const auto& entry : std::filesystem::directory_iterator(testing::source_path(dir))) {
      if (entry.path().filename() == "LIST") continue;
      std::ifstream file(entry.path(), std::ios::binary);
      std::ostringstream text;
      text << file.rdbuf();
      auto clip = parse_bvh(text.str());
      if (clip.ok()) {
        EXPECT_GT(clip.value().frames, 0);
        EXPECT_TRUE(parse_bvh(format_bvh(clip.value())).ok()) << entry.path();
      } else {
        EXPECT_EQ(clip.message().rfind("line ", 0), 0u) << entry.path() << ": " << clip.message();
      }
      ++count;
    }
  }
  EXPECT_GT(count, 100);
}

}  // namespace
}  // namespace motionstyle
