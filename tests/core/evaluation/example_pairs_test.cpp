#include <gtest/gtest.h>

#include <set>

#include "core/evaluation/example_eval.h"

namespace motionstyle {
namespace {

// Only the clips' styles and contents matter to the pairing; no clip is read.
std::vector<ExampleClip> clips(const std::vector<std::pair<std::string, std::string>>& style_content) {
  std::vector<ExampleClip> out;
  for (const auto& [style, content] : style_content) out.push_back({nullptr, style, content});
  return out;
}

TEST(ExamplePairs, EachContentGetsAClipOfAnotherStyleComparedWithEveryOtherStyle) {
  const auto contents = clips({{"normal", "walk"}, {"elderly", "walk"}, {"elderly", "run"}});
  const auto styles = clips({{"angry", "walk"}, {"sad", "run"}, {"sad", "walk"}, {"elderly", "walk"}});
  const auto pairs = example_pairs(contents, styles, 1, 2, 0, false);
  ASSERT_EQ(pairs.size(), 6u);
  for (const ExamplePair& p : pairs) {
    EXPECT_NE(p.style->style, p.content->style);
    std::set<std::string> others;
    for (const ExampleClip* o : p.others) others.insert(o->style);
    EXPECT_EQ(others.size(), 2u);  // Of the three styles, every one but the clip's own.
    EXPECT_FALSE(others.count(p.style->style));
  }
}

TEST(ExamplePairs, StylesLeftOutByTrainingAreTheOnlyClipsDrawn) {
  const auto contents = clips({{"normal", "walk"}, {"elderly", "walk"}});
  const auto styles = clips({{"angry", "walk"}, {"sad", "walk"}, {"happy", "walk"}, {"proud", "walk"}});
  const auto pairs = example_pairs(contents, styles, 3, 4, 0, true, {"angry", "sad"});
  ASSERT_EQ(pairs.size(), 8u);
  for (const ExamplePair& p : pairs) {
    EXPECT_TRUE(p.style->style == "angry" || p.style->style == "sad") << p.style->style;
    EXPECT_EQ(p.others.size(), 3u);  // Still compared against the styles it was trained on.
  }
}

}  // namespace
}  // namespace motionstyle
