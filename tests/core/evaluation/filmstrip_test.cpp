#include "core/evaluation/filmstrip.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "test_support.h"

namespace motionstyle {
namespace {

TEST(Filmstrip, DrawsEveryBoneOfEveryFrameInsideThePicture) {
  const Clip clip = testing::load_sample("dataset-2_walk_normal_001");
  auto analysis = analyse_clip(clip);
  ASSERT_TRUE(analysis.ok()) << analysis.message();
  const std::string svg = filmstrip_svg("walk", {{"a", &analysis.value()}, {"b", &analysis.value()}}, 4);

  double width = 0, height = 0;
  ASSERT_EQ(std::sscanf(svg.c_str(), "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%lf\" height=\"%lf\"", &width, &height), 2);
  int lines = 0;
  for (size_t at = svg.find("<line "); at != std::string::npos; at = svg.find("<line ", at + 1), ++lines) {
    double x1, y1, x2, y2;
    ASSERT_EQ(std::sscanf(svg.c_str() + at, "<line x1=\"%lf\" y1=\"%lf\" x2=\"%lf\" y2=\"%lf\"", &x1, &y1, &x2, &y2), 4);
    for (double x : {x1, x2}) {
      EXPECT_GE(x, 0.0);
      EXPECT_LE(x, width);
    }
    for (double y : {y1, y2}) {
      EXPECT_GE(y, 0.0);
      EXPECT_LE(y, height);
    }
  }
  // Per view: a floor line and a bone per joint but the two roots (joint_Root, Hips).
  const int bones = clip.skeleton->joint_count() - 2;
  EXPECT_EQ(lines, 2 * 4 * 2 * (bones + 1));
}

}  // namespace
}  // namespace motionstyle
