#include "client/server_pool.h"

#include <gtest/gtest.h>

namespace motionstyle {
namespace {

TEST(ServerPool, ParsesServerLists) {
  auto servers = parse_server_list("localhost:8080, ,http://10.0.0.2:9000/,https://farm.example");
  ASSERT_TRUE(servers.ok()) << servers.message();
  EXPECT_EQ(servers.value(), (std::vector<std::string>{"http://localhost:8080", "http://10.0.0.2:9000",
                                                        "https://farm.example"}));
  EXPECT_FALSE(parse_server_list("").ok());
  EXPECT_FALSE(parse_server_list("ftp://x:1").ok());
}

TEST(ServerPool, BackoffDoublesWithJitterUpToItsCapAndHonoursRetryAfter) {
  std::mt19937_64 rng(7);
  const RetryPolicy policy{6, 0.5, 4.0};
  for (int retry = 0; retry < 6; ++retry) {
    const double step = std::min(4.0, 0.5 * (1 << retry));
    double lowest = 1e9, highest = 0;
    for (int i = 0; i < 200; ++i) {
      const double d = retry_delay_seconds(retry, std::nullopt, policy, rng);
      lowest = std::min(lowest, d);
      highest = std::max(highest, d);
    }
    EXPECT_GE(lowest, step / 2) << retry;
    EXPECT_LE(highest, step) << retry;
    EXPECT_GT(highest - lowest, step / 4) << "no jitter at retry " << retry;
  }
  EXPECT_GE(retry_delay_seconds(0, 3.0, policy, rng), 3.0);
}

TEST(ServerPool, ReplyErrorsShowTheServersOwnMessage) {
  ServerReply reply{422, R"({"error": {"code": "unusable_motion", "message": "content.bvh: line 7: bad", "field": "content.bvh"}})",
                    "http://a:1", 1};
  EXPECT_EQ(reply_error(reply), "http://a:1 answered 422 unusable_motion: content.bvh: line 7: bad");
  EXPECT_EQ(reply_error({502, "<html>bad gateway</html>", "http://a:1", 1}), "http://a:1 answered 502");
  EXPECT_EQ(reply_error({0, "http://a:1: no answer (Connection error)", "http://a:1", 1}),
            "http://a:1: no answer (Connection error)");
}

}  // namespace
}  // namespace motionstyle
