#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <future>
#include <thread>

#include "core/motion/bvh.h"
#include "raw_http.h"
#include "server/motion_codec.h"
#include "server_process.h"

namespace motionstyle::testing {
namespace {

using nlohmann::json;

const std::string& walk_bvh() {
  static const std::string kText = read_text(sample_path("dataset-2_walk_normal_001"));
  return kText;
}

ServerProcess& shared_server() {
  static ServerProcess server({"--workers", "2", "--max-batch", "16"});
  return server;
}

json post(const std::string& path, const json& body, int expected_status, httplib::Headers headers = {}) {
  auto client = shared_server().client();
  auto response = client->Post(path.c_str(), headers, body.dump(), "application/json");
  EXPECT_TRUE(response) << path;
  if (!response) return {};
  EXPECT_EQ(response->status, expected_status) << path << ": " << response->body.substr(0, 300);
  return json::parse(response->body, nullptr, false);
}

TEST(Server, HealthReadinessStylesAndModels) {
  auto client = shared_server().client();
  auto health = client->Get("/healthz");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  auto ready = client->Get("/readyz");
  ASSERT_TRUE(ready);
  EXPECT_EQ(ready->status, 200);
  auto styles = client->Get("/styles");
  ASSERT_TRUE(styles);
  // The seven learnt styles of dataset 2 and dataset 1's thirteen by example.
  const json s = json::parse(styles->body);
  EXPECT_EQ(s["styles"].size(), 20u);
  int learnt = 0;
  for (const json& style : s["styles"]) {
    learnt += style["learnt"].get<bool>();
    if (style["name"] == "elderly") {
      EXPECT_TRUE(style["learnt"].get<bool>());
    }
    if (style["name"] == "angry") {
      EXPECT_FALSE(style["learnt"].get<bool>());
    }
  }
  EXPECT_EQ(learnt, 7);
  auto models = client->Get("/models");
  ASSERT_TRUE(models);
  EXPECT_EQ(json::parse(models->body)["models"].size(), 4u);
}

TEST(Server, TransferReturnsABvhOnTheContentsSkeleton) {
  const json out = post("/transfer", {{"content", {{"bvh", walk_bvh()}}}, {"style", {{"name", "elderly"}}}}, 200);
  ASSERT_TRUE(out.contains("motion"));
  auto clip = parse_bvh(out["motion"]["bvh"].get<std::string>());
  ASSERT_TRUE(clip.ok()) << clip.message();
  auto content = parse_bvh(walk_bvh());
  EXPECT_EQ(clip.value().frames, content.value().frames);
  EXPECT_EQ(clip.value().skeleton->joint_count(), content.value().skeleton->joint_count());
  EXPECT_EQ(out["contacts"].size(), static_cast<size_t>(clip.value().frames));
}

// The sample walk as a Motion in the JSON-array form, which carries full double precision.
json walk_arrays() {
  return server::write_motion(parse_bvh(walk_bvh()).value(), server::MotionForm::kArrays);
}

double largest_difference(const json& a, const json& b) {
  double worst = 0;
  EXPECT_EQ(a.size(), b.size());
  for (size_t f = 0; f < std::min(a.size(), b.size()); ++f) {
    EXPECT_EQ(a[f].size(), b[f].size());
    for (size_t i = 0; i < std::min(a[f].size(), b[f].size()); ++i) {
      worst = std::max(worst, std::fabs(a[f][i].get<double>() - b[f][i].get<double>()));
    }
  }
  return worst;
}

TEST(Server, ConcurrentBatchedResultsEqualUnbatchedOnes) {
  const json body = {{"content", walk_arrays()}, {"style", {{"name", "youthful"}}}};
  const json alone = post("/transfer", body, 200);
  ASSERT_TRUE(alone["motion"].contains("frames"));
  std::vector<std::future<json>> results;
  for (int i = 0; i < 32; ++i) results.push_back(std::async(std::launch::async, [&] { return post("/transfer", body, 200); }));
  for (auto& r : results) {
    const json j = r.get();
    ASSERT_TRUE(j.contains("motion"));
    // Degrees and cm. The networks run in float32 and other batch sizes give the same sums in
    // another order (OpenBLAS tiles rows by position in the batch; oneDNN off changes nothing):
    // measured up to 5.6e-5 on the written channels without the foot lock. The lock's two-bone
    // IK turns a nearly straight knee by the square root of a small difference, which magnifies
    // those: up to 2.5e-3 with it (and back under 1e-4 with StylizerOptions::lock_feet off).
    EXPECT_LT(largest_difference(j["motion"]["frames"], alone["motion"]["frames"]), 1e-2);
  }
}

TEST(Server, MotionsAsJsonArraysAreAnsweredInArraysAndMatchTheBvhForm) {
  const json from_bvh = post("/transfer", {{"content", {{"bvh", walk_bvh()}}}, {"style", {{"name", "elderly"}}}}, 200);
  const json from_arrays = post("/transfer", {{"content", walk_arrays()}, {"style", {{"name", "elderly"}}}}, 200);
  ASSERT_TRUE(from_arrays["motion"].contains("skeleton"));
  EXPECT_FALSE(from_arrays["motion"].contains("bvh"));
  const Clip bvh_answer = parse_bvh(from_bvh["motion"]["bvh"].get<std::string>()).value();
  const json bvh_rows = server::write_motion(bvh_answer, server::MotionForm::kArrays);
  EXPECT_EQ(from_arrays["motion"]["skeleton"], bvh_rows["skeleton"]);
  // The BVH text carries 6 decimals.
  EXPECT_LT(largest_difference(from_arrays["motion"]["frames"], bvh_rows["frames"]), 1e-5 + 5e-7);
  EXPECT_EQ(from_arrays["contacts"], from_bvh["contacts"]);

  json broken = walk_arrays();
  broken["skeleton"][3]["parent"] = "NoSuchJoint";
  const json error = post("/project", {{"motion", broken}}, 400);
  EXPECT_EQ(error["error"]["field"], "motion.skeleton[3].parent");
  json nan_like = walk_arrays();
  nan_like["frames"][2][5] = "x";
  EXPECT_EQ(post("/project", {{"motion", nan_like}}, 422)["error"]["field"], "motion.frames[2][5]");
}

TEST(Server, ABvhBodyWithQueryOptionsGetsTheSameClipAsBvhText) {
  const json as_json = post("/transfer", {{"content", {{"bvh", walk_bvh()}}}, {"style", {{"name", "exhausted"}}},
                                          {"factors", {{"contact", 0.5}}}, {"speed_scale", 1.1}}, 200);
  auto client = shared_server().client();
  auto raw = client->Post("/transfer?style=exhausted&contact_weight=0.5&speed_scale=1.1", walk_bvh(), "text/plain");
  ASSERT_TRUE(raw);
  ASSERT_EQ(raw->status, 200) << raw->body.substr(0, 300);
  EXPECT_EQ(raw->get_header_value("Content-Type").rfind("text/plain", 0), 0u);
  EXPECT_EQ(raw->get_header_value("X-Motion-Frames"), "273");
  EXPECT_EQ(raw->body, as_json["motion"]["bvh"].get<std::string>());

  auto projected = client->Post("/project?speed_scale=0.9", walk_bvh(), "application/octet-stream");
  ASSERT_TRUE(projected);
  EXPECT_EQ(projected->status, 200);
  EXPECT_TRUE(parse_bvh(projected->body).ok());

  const auto error_of = [&](const std::string& path, const std::string& body, int status) {
    auto r = client->Post(path.c_str(), body, "text/plain");
    EXPECT_TRUE(r);
    if (!r) return json();
    EXPECT_EQ(r->status, status) << path << ": " << r->body;
    return json::parse(r->body, nullptr, false)["error"];
  };
  EXPECT_EQ(error_of("/transfer", walk_bvh(), 400)["field"], "style");
  EXPECT_EQ(error_of("/transfer?style=elderly&tempo=2", walk_bvh(), 400)["message"], "unknown query parameter 'tempo'");
  EXPECT_EQ(error_of("/transfer?style=elderly&speed_scale=fast", walk_bvh(), 400)["field"], "speed_scale");
  EXPECT_NE(error_of("/project", "HIERARCHY\nROOT Hips\n", 422)["message"].get<std::string>().find("line 3"),
            std::string::npos);
}

TEST(Server, AStyleMixIsTakenAsJsonAndInTheQueryAndRefusedWhenMalformed) {
  const json mix = {{"mix", {{{"name", "elderly"}, {"weight", 0.6}}, {{"name", "feminine"}, {"weight", 0.4}}}}};
  const json as_json = post("/transfer", {{"content", {{"bvh", walk_bvh()}}}, {"style", mix}}, 200);
  ASSERT_TRUE(as_json.contains("motion"));
  auto client = shared_server().client();
  auto raw = client->Post("/transfer?style=elderly:0.6,feminine:0.4", walk_bvh(), "text/plain");
  ASSERT_TRUE(raw);
  ASSERT_EQ(raw->status, 200) << raw->body.substr(0, 300);
  EXPECT_EQ(raw->body, as_json["motion"]["bvh"].get<std::string>());
  // An entry may be a clip; the answer differs from the names' mix.
  const json with_clip = {{"mix", {{{"bvh", read_text(sample_path("dataset-2_walk_youthful_007"))}, {"weight", 0.5}},
                                   {{"name", "elderly"}, {"weight", 0.5}}}}};
  const json clip_answer = post("/transfer", {{"content", {{"bvh", walk_bvh()}}}, {"style", with_clip}}, 200);
  EXPECT_NE(clip_answer["motion"]["bvh"], as_json["motion"]["bvh"]);
  post("/interpolate", {{"content", {{"bvh", walk_bvh()}}}, {"target", mix}, {"steps", {{{"style", 0.5}}, {{"style", 1.0}}}}},
       200);

  auto bad_query = client->Post("/transfer?style=elderly:0.6,feminine", walk_bvh(), "text/plain");
  ASSERT_TRUE(bad_query);
  EXPECT_EQ(bad_query->status, 400);
  EXPECT_EQ(json::parse(bad_query->body)["error"]["field"], "style.mix[1].weight");
  const json negative = post("/transfer", {{"content", {{"bvh", walk_bvh()}}},
                                           {"style", {{"mix", {{{"name", "elderly"}, {"weight", 1}},
                                                               {{"name", "feminine"}, {"weight", -1}}}}}}}, 400);
  EXPECT_EQ(negative["error"]["code"], "invalid_field");
  EXPECT_EQ(negative["error"]["field"], "style.mix[1].weight");
  const json unknown = post("/transfer", {{"content", {{"bvh", walk_bvh()}}},
                                          {"style", {{"mix", {{{"name", "elderly"}, {"weight", 1}},
                                                              {{"name", "grumpy"}, {"weight", 1}}}}}}}, 422);
  EXPECT_EQ(unknown["error"]["code"], "unknown_style");
  EXPECT_EQ(unknown["error"]["field"], "style.mix[1].name");
  EXPECT_NE(unknown["error"]["message"].get<std::string>().find("active, active-d1, angry"), std::string::npos);
}

TEST(Server, EveryOtherEndpointAnswers) {
  const json motion = {{"bvh", walk_bvh()}};
  const json interp = post("/interpolate", {{"content", motion}, {"target", {{"name", "elderly"}}},
                                            {"steps", {{{"style", 0.0}}, {{"style", 1.0}}}}}, 200);
  EXPECT_EQ(interp["results"].size(), 2u);
  const json project = post("/project", {{"motion", motion}, {"speed_scale", 1.2}}, 200);
  EXPECT_TRUE(project.contains("motion"));
  const json edit = post("/edit-contacts", {{"motion", motion}, {"footsteps", {{{"foot", "left"}, {"start", 100}, {"end", 110}}}},
                                            {"iterations", 20}}, 200);
  EXPECT_TRUE(edit.contains("agreement_after"));
  const json metrics = post("/metrics", {{"motion", motion}, {"style", "normal"}}, 200);
  EXPECT_GE(metrics["contact_precision"].get<double>(), 0.0);
  EXPECT_TRUE(metrics["style"].contains("predicted"));
}

TEST(Server, BadInputGetsTheRightStatusAndNamesTheProblem) {
  auto client = shared_server().client();
  auto not_json = client->Post("/transfer", "{not json", "application/json");
  ASSERT_TRUE(not_json);
  EXPECT_EQ(not_json->status, 400);
  EXPECT_EQ(json::parse(not_json->body)["error"]["code"], "invalid_json");

  const json unknown = post("/transfer", {{"content", {{"bvh", walk_bvh()}}}, {"style", {{"name", "elderly"}}}, {"speed", 2}}, 400);
  EXPECT_EQ(unknown["error"]["field"], "speed");
  const json range = post("/transfer", {{"content", {{"bvh", walk_bvh()}}}, {"style", {{"name", "elderly"}}},
                                        {"factors", {{"style", 1.5}}}}, 400);
  EXPECT_EQ(range["error"]["field"], "factors.style");
  const json broken = post("/transfer", {{"content", {{"bvh", "HIERARCHY\nROOT Hips\n{\n"}}}, {"style", {{"name", "elderly"}}}}, 422);
  EXPECT_NE(broken["error"]["message"].get<std::string>().find("line"), std::string::npos);
  const json style = post("/transfer", {{"content", {{"bvh", walk_bvh()}}}, {"style", {{"name", "grumpy"}}}}, 422);
  EXPECT_EQ(style["error"]["code"], "unknown_style");
  const json missing = post("/project", {{"motion", {{"bvh", walk_bvh()}, {"joint_map", {{"Toes_L", "LeftToe"}}}}}}, 422);
  EXPECT_NE(missing["error"]["message"].get<std::string>().find("LeftToe"), std::string::npos);
  auto no_route = client->Get("/nope");
  ASSERT_TRUE(no_route);
  EXPECT_EQ(no_route->status, 404);
  // Still serving correctly afterwards.
  post("/transfer", {{"content", {{"bvh", walk_bvh()}}}, {"style", {{"name", "elderly"}}}}, 200);
}

TEST(Server, TheBadInputSuiteLeavesMemoryAndResultsAsTheyWere) {
  const json good = {{"content", {{"bvh", walk_bvh()}}}, {"style", {{"name", "elderly"}}}};
  const json before = post("/transfer", good, 200);
  for (int i = 0; i < 3; ++i) post("/transfer", good, 200);  // Let the allocator settle.
  const long rss_before = resident_kb(shared_server().pid());
  auto client = shared_server().client();
  std::string truncated = walk_bvh().substr(0, walk_bvh().size() / 2);
  for (int round = 0; round < 20; ++round) {
    client->Post("/transfer", "{\"content\": ", "application/json");
    post("/transfer", {{"content", {{"bvh", truncated}}}, {"style", {{"name", "elderly"}}}}, 422);
    post("/transfer", {{"content", {{"bvh", walk_bvh()}}}, {"style", {{"name", "elderly"}}}, {"factors", {{"style", "x"}}}}, 400);
    post("/project", {{"motion", {{"bvh", "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n}\nMOTION\nFrames: 2\nFrame Time: 0.0333\n0 0 nan\n0 0 0\n"}}}}, 422);
    post("/edit-contacts", {{"motion", {{"bvh", walk_bvh()}}}, {"contacts", {{0, 2}}}}, 400);
  }
  const json after = post("/transfer", good, 200);
  const long rss_after = resident_kb(shared_server().pid());
  EXPECT_EQ(after["motion"], before["motion"]);
  EXPECT_LE(rss_after, rss_before * 1.10) << rss_before << " kB before, " << rss_after << " kB after";
}

TEST(Server, RequestIdsAreEchoedOrMade) {
  auto client = shared_server().client();
  auto echoed = client->Get("/healthz", {{"X-Request-Id", "job-42"}});
  ASSERT_TRUE(echoed);
  EXPECT_EQ(echoed->get_header_value("X-Request-Id"), "job-42");
  auto made = client->Get("/healthz");
  ASSERT_TRUE(made);
  EXPECT_EQ(made->get_header_value("X-Request-Id").size(), 16u);
}

TEST(Server, PrometheusMetricsCountRequests) {
  post("/project", {{"motion", {{"bvh", walk_bvh()}}}}, 200);
  auto text = shared_server().client()->Get("/metrics");
  ASSERT_TRUE(text);
  EXPECT_NE(text->body.find("motionstyle_requests_total{endpoint=\"project\",code=\"200\"}"), std::string::npos);
  EXPECT_NE(text->body.find("motionstyle_batch_size_bucket"), std::string::npos);
  EXPECT_NE(text->body.find("motionstyle_queue_depth"), std::string::npos);
}

// HEAD of `path`, then GET of it, pipelined on one connection: had the HEAD's answer carried a
// body, the GET's answer would not parse.
std::pair<RawResponse, RawResponse> head_then_get(int port, const std::string& path) {
  RawConnection c(port);
  EXPECT_TRUE(c.send("HEAD " + path + " HTTP/1.1\r\nHost: x\r\n\r\nGET " + path + " HTTP/1.1\r\nHost: x\r\n\r\n"));
  RawResponse head = c.read_response(std::chrono::seconds(10), true);
  return {head, c.read_response(std::chrono::seconds(10))};
}

TEST(Server, HeadIsAnsweredLikeGetWithoutABody) {
  for (const std::string path : {"/healthz", "/readyz", "/styles", "/models", "/version", "/openapi.yaml", "/metrics"}) {
    const auto [head, get] = head_then_get(shared_server().port(), path);
    EXPECT_EQ(head.status, 200) << path;
    EXPECT_EQ(get.status, 200) << path;
    EXPECT_FALSE(get.body.empty()) << path;
    EXPECT_EQ(head.header("Content-Type"), get.header("Content-Type")) << path;
    EXPECT_FALSE(head.header("X-Request-Id").empty()) << path;
    // The metrics text changes between the two (the HEAD is counted).
    if (path != "/metrics") {
      EXPECT_EQ(head.header("Content-Length"), get.header("Content-Length")) << path;
    }
  }
  // Where GET is allowed, so is HEAD; a HEAD of a POST-only route gets 405 (and no body either).
  const auto [wrong, after] = head_then_get(shared_server().port(), "/transfer");
  EXPECT_EQ(wrong.status, 405);
  EXPECT_EQ(wrong.header("Allow"), "POST, OPTIONS");
  EXPECT_EQ(after.status, 405);
  RawConnection c(shared_server().port());
  ASSERT_TRUE(c.send("DELETE /healthz HTTP/1.1\r\nHost: x\r\n\r\nPUT /metrics HTTP/1.1\r\nHost: x\r\n\r\n"));
  const RawResponse health = c.read_response(), metrics = c.read_response();
  EXPECT_EQ(health.status, 405);
  EXPECT_EQ(health.header("Allow"), "GET, HEAD, OPTIONS");
  EXPECT_EQ(metrics.status, 405);
  EXPECT_EQ(metrics.header("Allow"), "GET, HEAD, POST, OPTIONS");
}

TEST(ServerPage, HeadOfThePageAndItsFilesIsTheirGetWithoutTheBody) {
  const std::string dir = scratch_dir() + "/head_page";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/index.html") << "<!doctype html><title>motionstyle</title>";
  std::ofstream(dir + "/app.js") << "console.log('motionstyle');";
  ServerProcess server({"--workers", "1", "--web-dir", dir});
  for (const std::string path : {"/", "/app.js"}) {
    const auto [head, get] = head_then_get(server.port(), path);
    EXPECT_EQ(head.status, 200) << path;
    EXPECT_EQ(get.status, 200) << path;
    EXPECT_FALSE(get.body.empty()) << path;
    EXPECT_EQ(head.header("Content-Type"), get.header("Content-Type")) << path;
    EXPECT_EQ(head.header("Content-Length"), get.header("Content-Length")) << path;
    EXPECT_EQ(head.header("Cache-Control"), "no-cache") << path;
  }
  EXPECT_EQ(server.stop(), 0);
}

TEST(ServerLimits, TooLargeBodiesGet413AndMissingKeys401) {
  const std::string key_file = motionstyle::testing::scratch_dir() + "/keys.txt";
  FILE* f = fopen(key_file.c_str(), "w");
  fputs("secret-key\n", f);
  fclose(f);
  ServerProcess server({"--max-body-mb", "1", "--api-key-file", key_file, "--workers", "1"});
  auto client = server.client();
  const json body = {{"content", {{"bvh", walk_bvh()}}}, {"style", {{"name", "elderly"}}}};
  auto no_key = client->Post("/transfer", body.dump(), "application/json");
  ASSERT_TRUE(no_key);
  EXPECT_EQ(no_key->status, 401);
  auto health = client->Get("/healthz");  // Health stays open.
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  auto ok = client->Post("/transfer", {{"X-API-Key", "secret-key"}}, body.dump(), "application/json");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200);
  const std::string huge(2 << 20, ' ');
  auto too_large = client->Post("/transfer", {{"X-API-Key", "secret-key"}}, huge, "application/json");
  ASSERT_TRUE(too_large);
  EXPECT_EQ(too_large->status, 413);
  EXPECT_EQ(server.stop(), 0);
}

// `count` POSTs of `body` at once, each on its own connection; their HTTP statuses (-1: no answer).
std::vector<std::future<int>> post_concurrently(const ServerProcess& server, const std::string& path, const json& body,
                                                int count) {
  std::vector<std::future<int>> statuses;
  for (int i = 0; i < count; ++i) {
    statuses.push_back(std::async(std::launch::async, [&server, path, text = body.dump()] {
      auto r = server.client()->Post(path.c_str(), text, "application/json");
      return r ? r->status : -1;
    }));
  }
  return statuses;
}

TEST(ServerLimits, AFullQueueGets503AndAnExpiredDeadline504) {
  ServerProcess server({"--workers", "1", "--max-queue", "1", "--max-batch", "1", "--max-delay-ms", "0"});
  const json body = {{"content", {{"bvh", read_text(sample_path("dataset-2_walk_elderly_002"))}}}, {"style", {{"name", "elderly"}}}};
  std::vector<std::future<int>> statuses = post_concurrently(server, "/transfer", body, 8);
  int overloaded = 0, done = 0;
  for (auto& s : statuses) {
    const int status = s.get();
    overloaded += status == 503;
    done += status == 200;
  }
  EXPECT_GT(overloaded, 0);
  EXPECT_GT(done, 0);
  auto expired = server.client()->Post("/transfer", {{"X-Request-Timeout-Ms", "1"}}, body.dump(), "application/json");
  ASSERT_TRUE(expired);
  EXPECT_EQ(expired->status, 504);
  EXPECT_EQ(server.stop(), 0);
}

// Sends a whole request on a raw socket, then closes it without reading the answer.
void send_and_hang_up(int port, const std::string& path, const std::string& body) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  const std::string request = "POST " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                              "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
  ASSERT_EQ(write(fd, request.data(), request.size()), static_cast<ssize_t>(request.size()));
  close(fd);
}

double sample_value(const std::string& metrics, const std::string& name) {
  const size_t at = metrics.find("\n" + name + " ");
  return at == std::string::npos ? -1 : std::stod(metrics.substr(at + name.size() + 2));
}

TEST(ServerLimits, ARequestWhoseClientHungUpIsDroppedBeforeCompute) {
  ServerProcess server({"--workers", "1", "--max-batch", "1"});
  // Keep the only worker busy, so that the next request waits in the queue.
  const json edit = {{"motion", {{"bvh", walk_bvh()}}}, {"swap_legs", true}, {"iterations", 600}};
  auto busy = std::async(std::launch::async, [&] {
    auto r = server.client()->Post("/edit-contacts", edit.dump(), "application/json");
    return r ? r->status : -1;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const std::string batches_before = server.client()->Get("/metrics")->body;
  const json transfer = {{"content", {{"bvh", walk_bvh()}}}, {"style", {{"name", "elderly"}}}};
  send_and_hang_up(server.port(), "/transfer", transfer.dump());
  EXPECT_EQ(busy.get(), 200);
  std::string metrics;
  for (int i = 0; i < 100 && metrics.find("code=\"499\"") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    metrics = server.client()->Get("/metrics")->body;
  }
  EXPECT_NE(metrics.find("motionstyle_requests_total{endpoint=\"transfer\",code=\"499\"} 1"), std::string::npos) << metrics;
  // No forward pass ran for it: the batch count is what it was before it came.
  EXPECT_EQ(sample_value(metrics, "motionstyle_batch_size_count"), sample_value(batches_before, "motionstyle_batch_size_count"));
  // The server goes on serving.
  auto after = server.client()->Post("/transfer", transfer.dump(), "application/json");
  ASSERT_TRUE(after);
  EXPECT_EQ(after->status, 200);
}

TEST(ServerLimits, SigtermFinishesWhatWasAcceptedAndExitsZero) {
  ServerProcess server({"--workers", "1", "--max-batch", "4"});
  const json body = {{"content", {{"bvh", read_text(sample_path("dataset-2_walk_elderly_002"))}}}, {"style", {{"name", "elderly"}}}};
  std::vector<std::future<int>> statuses = post_concurrently(server, "/transfer", body, 6);
  std::this_thread::sleep_for(std::chrono::milliseconds(150));  // All six are in by now.
  EXPECT_EQ(server.stop(), 0);
  for (auto& s : statuses) EXPECT_EQ(s.get(), 200);  // None accepted was dropped.
}

}  // namespace
}  // namespace motionstyle::testing
