#include "server/request_parsing.h"

#include <gtest/gtest.h>

#include "core/motion/bvh.h"
#include "server_process.h"

namespace motionstyle::server {
namespace {

using nlohmann::json;

const json& walk_arrays() {
  static const json kArrays =
      write_motion(parse_bvh(testing::read_text(testing::sample_path("dataset-2_walk_normal_001"))).value(),
                   MotionForm::kArrays);
  return kArrays;
}

// The ApiError a parse throws (fails the test when it throws none).
template <typename Parse>
ApiError error_of(Parse parse) {
  try {
    parse();
  } catch (const ApiError& e) {
    return e;
  }
  ADD_FAILURE() << "no error";
  return ApiError(ErrorKind::kInternal, "none");
}

TEST(RequestParsing, RefusesAHugeValueNamingTheEntry) {
  json motion = walk_arrays();
  motion["frames"][3][7] = -1e308;
  const ApiError e = error_of([&] { parse_transfer({{"content", motion}, {"style", {{"name", "elderly"}}}}); });
  EXPECT_EQ(e.status(), 422);
  EXPECT_EQ(e.field, "content.frames[3][7]");
}

TEST(RequestParsing, RefusesAHugeOffsetNamingIt) {
  json motion = walk_arrays();
  motion["skeleton"][2]["offset"][1] = 1e300;
  const ApiError e = error_of([&] { parse_project({{"motion", motion}}); });
  EXPECT_EQ(e.status(), 422);
  EXPECT_EQ(e.field, "motion.skeleton[2].offset[1]");
}

TEST(RequestParsing, DoesNotTruncateContactIntegers) {
  const json body = {{"motion", walk_arrays()}, {"contacts", {{4294967297ULL, 4294967296ULL}, {0, 1}}}};
  const ApiError e = error_of([&] { parse_edit_contacts(body); });
  EXPECT_EQ(e.status(), 400);
  EXPECT_EQ(e.field, "contacts[0][0]");
}

TEST(RequestParsing, QuotesOnlyAShortPrefixOfAnUnknownKey) {
  const std::string key(1 << 20, 'k');
  const ApiError e = error_of([&] { parse_transfer({{key, 1}}); });
  EXPECT_EQ(e.status(), 400);
  EXPECT_LT(e.field.size(), 100u);
  EXPECT_LT(std::string(e.what()).size(), 200u);
}

TEST(RequestParsing, RefusesQueryTextThatIsNotUtf8) {
  QueryParams params{{"style", "\xFF"}};
  EXPECT_EQ(error_of([&] { transfer_body_from_query(params, ""); }).field, "style");
  QueryParams unknown{{"\xFF", "1"}, {"style", "elderly"}};
  const ApiError e = error_of([&] { transfer_body_from_query(unknown, ""); });
  EXPECT_EQ(e.status(), 400);
  EXPECT_EQ(e.field, "\\xFF");
}

TEST(RequestParsing, UsesTheEnginesLimits) {
  json slow = {{"motion", walk_arrays()}, {"speed_scale", 0.01}};
  EXPECT_EQ(error_of([&] { parse_project(slow); }).field, "speed_scale");
  json edit = {{"motion", walk_arrays()}, {"swap_legs", true}, {"iterations", 2001}};
  EXPECT_EQ(error_of([&] { parse_edit_contacts(edit); }).field, "iterations");
}

}  // namespace
}  // namespace motionstyle::server
