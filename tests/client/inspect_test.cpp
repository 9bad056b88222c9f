#include "client/inspect.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "client/svg_plot.h"
#include "core/motion/bvh.h"
#include "test_support.h"

namespace motionstyle {
namespace {

TEST(Inspect, JsonHasFramesFpsJointsAndContactsPerFrame) {
  const std::string path = testing::sample_path("dataset-2_walk_youthful_007");
  const Clip clip = testing::load_sample("dataset-2_walk_youthful_007");
  const nlohmann::json j = nlohmann::json::parse(report_json(inspect_clip(path, clip, {})));
  EXPECT_EQ(j["frames"], 212);
  EXPECT_NEAR(j["fps"].get<double>(), 30.0, 1e-3);
  ASSERT_EQ(j["joints"].size(), 22u);
  EXPECT_EQ(j["joints"][1], "Hips");
  ASSERT_EQ(j["contacts"].size(), 212u);
  EXPECT_EQ(j["contacts"][0].size(), 2u);
  int left_down = 0;
  for (const auto& c : j["contacts"]) left_down += c[0].get<int>();
  EXPECT_GT(left_down, 60);
  EXPECT_LT(left_down, 160);
  EXPECT_GE(j["touch_downs"]["left"].get<int>(), 5);
  EXPECT_TRUE(j["missing_joints"].empty());
}

TEST(Inspect, NamesTheMissingJointsOfAnotherRig) {
  auto clip = parse_bvh(
      "HIERARCHY\nROOT pelvis\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition "
      "Zrotation Xrotation Yrotation\nJOINT Spine\n{\nOFFSET 0 10 0\nCHANNELS 3 Zrotation "
      "Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 5 0\n}\n}\n}\nMOTION\nFrames: 1\n"
      "Frame Time: 0.04\n0 90 0 0 0 0 0 0 0\n");
  ASSERT_TRUE(clip.ok()) << clip.message();
  const InspectReport report = inspect_clip("tiny.bvh", clip.value(), {});
  EXPECT_EQ(report.missing_joints.front(), "Hips");
  EXPECT_EQ(report.missing_joints.size(), 20u);  // 21 model joints but Spine (scene root optional).
  EXPECT_NE(report_text(report).find("missing joints: Hips Chest"), std::string::npos);
  EXPECT_TRUE(nlohmann::json::parse(report_json(report))["contacts"].is_null());
  EXPECT_NEAR(report.fps, 25.0, 1e-9);
}

TEST(Inspect, TextSummarisesPathAndSteps) {
  const Clip clip = testing::load_sample("dataset-2_walk-turn-left_exhausted_004");
  const InspectReport report = inspect_clip("turn.bvh", clip, {});
  ASSERT_TRUE(report.turn_degrees.has_value());
  EXPECT_GT(*report.turn_degrees, 60);
  EXPECT_GT(*report.path_length_cm, 200);
  EXPECT_NE(report_text(report).find("touch-downs"), std::string::npos);
}

// A game's walk loop in place: the loop and the belt are found, and the contacts read off it.
TEST(Inspect, AGameLoopInPlaceIsReadAsALoopOnATreadmill) {
  const InspectReport report = inspect_clip("loop.bvh", testing::game_walk_loop(true), {});
  ASSERT_TRUE(report.loop_frames.has_value());
  EXPECT_TRUE(report.restyled_as_loop);
  ASSERT_TRUE(report.in_place_stride_cm_s.has_value());
  EXPECT_GT(*report.in_place_stride_cm_s, 80.0);
  EXPECT_GE(report.steps_left + report.steps_right, 1);
  const std::string text = report_text(report);
  EXPECT_NE(text.find("loop: its last pose meets its first"), std::string::npos) << text;
  EXPECT_NE(text.find("in place: the feet stride"), std::string::npos) << text;
  const nlohmann::json j = nlohmann::json::parse(report_json(report));
  EXPECT_TRUE(j["loop"]["restyled_as_loop"].get<bool>());
  EXPECT_GT(j["in_place_stride_cm_s"].get<double>(), 80.0);
  // A walk that travels is neither.
  const InspectReport walk = inspect_clip("walk.bvh", testing::load_sample("dataset-2_walk_normal_001"), {});
  EXPECT_FALSE(walk.loop_frames.has_value());
  EXPECT_FALSE(walk.in_place_stride_cm_s.has_value());
}

TEST(HipContactSvg, DrawsBothCurvesAndOneBarPerContact) {
  const Clip clip = testing::load_sample("dataset-2_run_active_003");
  const InspectReport report = inspect_clip("run.bvh", clip, {});
  const std::string svg =
      render_hip_contact_svg({"run <fast> & light", clip.frame_time, report.hip, report.contacts});
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("run &lt;fast&gt; &amp; light"), std::string::npos);
  size_t polylines = 0;
  for (size_t at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1)) ++polylines;
  EXPECT_EQ(polylines, 2u);
  // Each contact run is a bar and a shaded band: 2 rects per run, plus 3 frames/background.
  const int runs = report.steps_left + report.steps_right + (report.contacts[0][0] ? 1 : 0) +
                   (report.contacts[0][1] ? 1 : 0);
  size_t rects = 0;
  for (size_t at = svg.find("<rect"); at != std::string::npos; at = svg.find("<rect", at + 1)) ++rects;
  EXPECT_EQ(rects, static_cast<size_t>(2 * runs + 3));
}

}  // namespace
}  // namespace motionstyle
