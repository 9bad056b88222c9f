#include "core/evaluation/filmstrip.h"

#include <gtest/gtest.h>

#include <regex>

#include "test_support.h"

namespace motionstyle {
namespace {

TEST(Filmstrip, DrawsEveryBoneOfEveryFrameInsideThePicture) {
  const Clip clip = testing::load_sample("dataset-2_walk_normal_001");
  auto analysis = analyse_clip(clip);
  ASSERT_TRUE(analysis.ok()) << analysis.message();
  const std::string svg = filmstrip_svg("walk", {{"a", &analysis.value()}, {"b", &analysis.value()}}, 4);

  const std::regex size("width=\"([0-9.]+)\" height=\"([0-9.]+)\"");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, size));
  const double width = std::stod(m[1]), height = std::stod(m[2]);
  const std::regex line("<line x1=\"([-0-9.]+)\" y1=\"([-0-9.]+)\" x2=\"([-0-9.]+)\" y2=\"([-0-9.]+)\"");
  int lines = 0;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), line); it != std::sregex_iterator(); ++it, ++lines) {
    for (int c = 1; c <= 4; c += 2) {
      EXPECT_GE(std::stod((*it)[c]), 0.0);
      EXPECT_LE(std::stod((*it)[c]), width);
      EXPECT_GE(std::stod((*it)[c + 1]), 0.0);
      EXPECT_LE(std::stod((*it)[c + 1]), height);
    }
  }
  // Per view: a floor line and a bone per joint but the two roots (joint_Root, Hips).
  const int bones = clip.skeleton->joint_count() - 2;
  EXPECT_EQ(lines, 2 * 4 * 2 * (bones + 1));
}

}  // namespace
}  // namespace motionstyle
