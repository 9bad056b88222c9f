// A bundled style's fitted code beside its clip (core/stylize/style_code_file.h).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/stylize/style_code_file.h"

namespace motionstyle {
namespace {

class StyleCodeFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("style_code_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string clip() const { return (dir_ / "angry.bvh").string(); }
  void write(const std::string& text) const { std::ofstream(dir_ / "angry.code.json") << text; }

  std::filesystem::path dir_;
};

TEST_F(StyleCodeFile, NoFileIsNoCode) {
  auto code = read_style_code(clip(), 3);
  ASSERT_TRUE(code.ok()) << code.message();
  EXPECT_FALSE(code.value().has_value());
}

TEST_F(StyleCodeFile, ReadsTheCodeBesideTheClip) {
  write(R"({"style": "angry", "code": [0.5, -1, 2.25]})");
  auto code = read_style_code(clip(), 3);
  ASSERT_TRUE(code.ok()) << code.message();
  ASSERT_TRUE(code.value().has_value());
  EXPECT_EQ(*code.value(), (std::vector<float>{0.5f, -1.f, 2.25f}));
}

TEST_F(StyleCodeFile, AMalformedFileIsAnErrorNamingIt) {
  for (const char* text : {"{not json", R"({"style": "angry"})", R"({"code": [1, 2]})", R"({"code": [1, "x", 3]})"}) {
    write(text);
    auto code = read_style_code(clip(), 3);
    ASSERT_FALSE(code.ok()) << text;
    EXPECT_NE(code.message().find("angry.code.json"), std::string::npos) << code.message();
  }
}

}  // namespace
}  // namespace motionstyle
