// CORS as a browser exercises it, header by header (the real-browser test is under tests/web).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "server/cors.h"
#include "server_process.h"

namespace motionstyle::testing {
namespace {

using nlohmann::json;

ServerProcess& cors_server() {
  static ServerProcess server({"--workers", "1", "--cors-origins", "http://tool.example:3000, https://other.example"});
  return server;
}

TEST(Cors, APreflightFromAnAllowedOriginGets204WithWhatItMaySend) {
  auto r = cors_server().client()->Options("/transfer", {{"Origin", "http://tool.example:3000"},
                                                          {"Access-Control-Request-Method", "POST"},
                                                          {"Access-Control-Request-Headers", "content-type,x-api-key"}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 204);
  EXPECT_EQ(r->get_header_value("Access-Control-Allow-Origin"), "http://tool.example:3000");
  EXPECT_EQ(r->get_header_value("Access-Control-Allow-Methods"), "POST, OPTIONS");
  const std::string headers = r->get_header_value("Access-Control-Allow-Headers");
  for (const char* h : {"Content-Type", "Authorization", "X-API-Key", "X-Request-Id", "X-Request-Timeout-Ms"}) {
    EXPECT_NE(headers.find(h), std::string::npos) << h;
  }
  EXPECT_FALSE(r->get_header_value("Access-Control-Max-Age").empty());
  EXPECT_EQ(r->get_header_value("Vary"), "Origin");
}

TEST(Cors, EveryAnswerToAnAllowedOriginCarriesTheHeadersErrorsIncluded) {
  auto client = cors_server().client();
  const httplib::Headers origin = {{"Origin", "https://other.example"}};
  auto styles = client->Get("/styles", origin);
  ASSERT_TRUE(styles);
  EXPECT_EQ(styles->status, 200);
  EXPECT_EQ(styles->get_header_value("Access-Control-Allow-Origin"), "https://other.example");
  EXPECT_NE(styles->get_header_value("Access-Control-Expose-Headers").find("X-Request-Id"), std::string::npos);
  auto bad = client->Post("/transfer", origin, "{", "application/json");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
  EXPECT_EQ(bad->get_header_value("Access-Control-Allow-Origin"), "https://other.example");
}

TEST(Cors, AnotherOriginIsRefusedBeforeAnythingRuns) {
  auto client = cors_server().client();
  const std::string before = client->Get("/metrics")->body;
  auto r = client->Post("/transfer?style=elderly", {{"Origin", "http://evil.example"}},
                        read_text(sample_path("dataset-2_walk_normal_001")), "text/plain");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 403);
  EXPECT_EQ(json::parse(r->body)["error"]["code"], "origin_not_allowed");
  EXPECT_TRUE(r->get_header_value("Access-Control-Allow-Origin").empty());
  auto preflight = client->Options("/transfer", {{"Origin", "http://evil.example"}, {"Access-Control-Request-Method", "POST"}});
  ASSERT_TRUE(preflight);
  EXPECT_EQ(preflight->status, 403);
  // Its own origin (a page the server itself serves) is always allowed.
  auto own = client->Get("/healthz", {{"Origin", "http://127.0.0.1:" + std::to_string(cors_server().port())},
                                      {"Host", "127.0.0.1:" + std::to_string(cors_server().port())}});
  ASSERT_TRUE(own);
  EXPECT_EQ(own->status, 200);
}

TEST(CorsPolicy, RefusesASettingThatIsNotAnOrigin) {
  EXPECT_FALSE(server::CorsPolicy::Parse("tool.example").ok());
  EXPECT_FALSE(server::CorsPolicy::Parse("http://tool.example/path").ok());
  EXPECT_TRUE(server::CorsPolicy::Parse("*").ok());
  EXPECT_FALSE(server::CorsPolicy::Parse("").value().enabled());
}

}  // namespace
}  // namespace motionstyle::testing
