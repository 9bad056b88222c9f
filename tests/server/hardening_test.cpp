// The hostile-client reproducers of issue 11, each against a real server on loopback.
#include <gtest/gtest.h>
#include <signal.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <functional>
#include <future>
#include <thread>

#include "core/motion/bvh.h"
#include "raw_http.h"
#include "server/motion_codec.h"
#include "server_process.h"

namespace motionstyle::testing {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;

const std::string& walk_bvh() {
  static const std::string kText = read_text(sample_path("dataset-2_walk_normal_001"));
  return kText;
}

json walk_arrays() { return server::write_motion(parse_bvh(walk_bvh()).value(), server::MotionForm::kArrays); }

// Short receive deadlines so that the slow-client tests take seconds, and one worker so that
// a long job keeps the next one waiting.
ServerProcess& hardened_server() {
  static ServerProcess server({"--workers", "1", "--max-batch", "16", "--header-timeout-ms", "1500",
                               "--body-timeout-ms", "1500", "--max-body-mb", "2"});
  return server;
}

std::string request_text(const std::string& method, const std::string& target, const std::string& body = "",
                         const std::string& type = "application/json", const std::string& extra_headers = "") {
  std::string r = method + " " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\n" + extra_headers;
  if (!body.empty() || method == "POST") {
    r += "Content-Type: " + type + "\r\nContent-Length: " + std::to_string(body.size()) + "\r\n";
  }
  return r + "\r\n" + body;
}

RawResponse exchange(int port, const std::string& request, std::chrono::milliseconds timeout = 60s) {
  RawConnection c(port);
  EXPECT_TRUE(c.connected());
  c.send(request);
  return c.read_response(timeout);
}

std::string metrics_text(const ServerProcess& server) { return server.client()->Get("/metrics")->body; }

long counter(const std::string& metrics, const std::string& endpoint, int code) {
  const std::string key = "motionstyle_requests_total{endpoint=\"" + endpoint + "\",code=\"" + std::to_string(code) + "\"} ";
  const size_t at = metrics.find(key);
  return at == std::string::npos ? 0 : std::stol(metrics.substr(at + key.size()));
}

// The value of the unlabelled sample `name` in a GET /metrics text; -1 when it is absent.
double sample(const std::string& metrics, const std::string& name) {
  const size_t at = metrics.find("\n" + name + " ");
  return at == std::string::npos ? -1 : std::stod(metrics.substr(at + name.size() + 2));
}

// Whether `condition` holds within `within`, asked every 20 ms.
bool eventually(const std::function<bool()>& condition, std::chrono::milliseconds within = 3s) {
  const auto until = std::chrono::steady_clock::now() + within;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(20ms);
  }
  return true;
}

bool alive(pid_t pid) { return kill(pid, 0) == 0; }

// A clip of about `seconds` made of the sample walk's frames repeated.
json long_clip(double seconds) {
  Clip clip = parse_bvh(walk_bvh()).value();
  const int frames = static_cast<int>(seconds / clip.frame_time);
  std::vector<double> values;
  for (int f = 0; f < frames; ++f) {
    const double* row = clip.frame(f % clip.frames);
    values.insert(values.end(), row, row + clip.stride());
  }
  clip.values = std::move(values);
  clip.frames = frames;
  return server::write_motion(clip, server::MotionForm::kBvh);
}

TEST(Hardening, ADeadlinePassingMidComputeGets504AndTheServerStaysUp) {
  ServerProcess& server = hardened_server();
  const auto post = [&](const char* path, const json& body, const char* timeout_ms) {
    auto r = server.client()->Post(path, {{"X-Request-Timeout-Ms", timeout_ms}}, body.dump(), "application/json");
    return r ? r->status : -1;
  };
  EXPECT_EQ(post("/edit-contacts", {{"motion", {{"bvh", walk_bvh()}}}, {"swap_legs", true}, {"iterations", 400}}, "100"), 504);
  json steps = json::array();
  for (int i = 0; i < 64; ++i) steps.push_back({{"style", i / 63.0}});
  EXPECT_EQ(post("/interpolate", {{"content", {{"bvh", walk_bvh()}}}, {"target", {{"name", "elderly"}}}, {"steps", steps}}, "100"), 504);
  EXPECT_EQ(post("/metrics", {{"motion", long_clip(30)}}, "20"), 504);
  // The jobs finish after their handlers have answered; the next request waits for them.
  const json transfer = {{"content", {{"bvh", walk_bvh()}}}, {"style", {{"name", "elderly"}}}};
  EXPECT_EQ(post("/transfer", transfer, "60000"), 200);
  EXPECT_TRUE(alive(server.pid()));
}

TEST(Hardening, TheServersOwnDeadlineAlsoEndsInA504) {
  ServerProcess server({"--workers", "1", "--request-timeout-ms", "300"});
  const json edit = {{"motion", {{"bvh", walk_bvh()}}}, {"swap_legs", true}, {"iterations", 600}};
  auto r = server.client()->Post("/edit-contacts", edit.dump(), "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 504);
  std::this_thread::sleep_for(2s);  // Past the job's end.
  auto health = server.client()->Get("/healthz");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  EXPECT_EQ(server.stop(), 0);
}

TEST(Hardening, DrippingClientsGet408AndDoNotStallOthers) {
  ServerProcess& server = hardened_server();
  std::vector<std::unique_ptr<RawConnection>> drips;
  for (int i = 0; i < 200; ++i) {
    drips.push_back(std::make_unique<RawConnection>(server.port()));
    ASSERT_TRUE(drips.back()->connected());
    // Half drip their headers, half their body.
    drips.back()->send(i % 2 ? std::string("GET /healthz HTTP/1.1\r\nX-Slow: ")
                             : std::string("POST /transfer HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                                           "Content-Length: 1000\r\n\r\n{"));
  }
  std::atomic<bool> dripping{true};
  std::thread dripper([&] {
    while (dripping) {
      for (auto& d : drips) d->send("a");
      std::this_thread::sleep_for(200ms);
    }
  });
  // Others are served meanwhile.
  auto health = server.client()->Get("/healthz");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  const json transfer = {{"content", {{"bvh", walk_bvh()}}}, {"style", {{"name", "elderly"}}}};
  auto done = server.client()->Post("/transfer", transfer.dump(), "application/json");
  ASSERT_TRUE(done);
  EXPECT_EQ(done->status, 200);
  // Past their deadline (1.5 s) every dripping connection is answered 408 and closed.
  int timed_out = 0;
  for (auto& d : drips) timed_out += d->read_response(5s).status == 408;
  dripping = false;
  dripper.join();
  EXPECT_EQ(timed_out, 200);
  EXPECT_GE(counter(metrics_text(server), "http", 408) + counter(metrics_text(server), "transfer", 408) +
                counter(metrics_text(server), "healthz", 408),
            200);
}

TEST(Hardening, AConnectionThatSendsNothingGets408AndIsClosed) {
  ServerProcess& server = hardened_server();  // --header-timeout-ms 1500
  RawConnection silent(server.port());
  ASSERT_TRUE(silent.connected());
  const auto opened = std::chrono::steady_clock::now();
  const RawResponse r = silent.read_response(5s);
  const auto waited = std::chrono::steady_clock::now() - opened;
  EXPECT_EQ(r.status, 408);
  EXPECT_EQ(r.header("Connection"), "close");
  EXPECT_FALSE(r.header("X-Request-Id").empty());
  const json body = json::parse(r.body, nullptr, false);
  ASSERT_FALSE(body.is_discarded()) << r.body;
  EXPECT_EQ(body["error"]["code"], "request_timeout");
  EXPECT_GE(waited, 1400ms);
  EXPECT_LT(waited, 2500ms);  // Within the header timeout and a second.
  EXPECT_TRUE(silent.wait_closed(1s));
}

TEST(HardeningBudget, BodiesPastTheInflightBudgetGet503UntilTheBodiesBeforeThemAreGone) {
  ServerProcess server({"--workers", "1", "--max-body-mb", "1", "--max-inflight-mb", "1"});
  const auto inflight = [&] { return sample(metrics_text(server), "motionstyle_http_inflight_bytes"); };
  // Each declares 400 kB and sends the first kB of it: two hold 800 kB of the 1 MiB.
  const auto start_body = [&] {
    auto c = std::make_unique<RawConnection>(server.port());
    EXPECT_TRUE(c->send("POST /transfer?style=elderly HTTP/1.1\r\nHost: x\r\nContent-Type: text/plain\r\n"
                        "Content-Length: 400000\r\n\r\n" + walk_bvh().substr(0, 1000)));
    return c;
  };
  auto first = start_body(), second = start_body();
  ASSERT_TRUE(eventually([&] { return inflight() >= 800000; })) << inflight();
  auto third = start_body();
  const RawResponse refused = third->read_response(5s);
  EXPECT_EQ(refused.status, 503);
  EXPECT_EQ(refused.header("Retry-After"), "1");
  EXPECT_EQ(refused.header("Connection"), "close");
  EXPECT_FALSE(refused.header("X-Request-Id").empty());
  const json error = json::parse(refused.body, nullptr, false);
  ASSERT_FALSE(error.is_discarded()) << refused.body;
  EXPECT_EQ(error["error"]["code"], "overloaded");
  EXPECT_TRUE(third->wait_closed(1s));
  // Requests without a body are served meanwhile; a whole walk (360 kB) would pass the budget.
  auto health = server.client()->Get("/healthz");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  const std::string walk = request_text("POST", "/transfer?style=elderly", walk_bvh(), "text/plain");
  EXPECT_EQ(exchange(server.port(), walk, 5s).status, 503);
  const std::string metrics = metrics_text(server);
  EXPECT_EQ(sample(metrics, "motionstyle_http_inflight_budget_bytes"), 1048576.0);
  EXPECT_EQ(sample(metrics, "motionstyle_http_inflight_refusals_total"), 2.0);
  EXPECT_NE(metrics.find("# TYPE motionstyle_http_inflight_bytes gauge"), std::string::npos);
  EXPECT_NE(metrics.find("# TYPE motionstyle_http_inflight_refusals_total counter"), std::string::npos);
  EXPECT_EQ(counter(metrics, "transfer", 503), 2);
  // The two hang up: their reservations go with them, and the walk gets in.
  first.reset();
  second.reset();
  ASSERT_TRUE(eventually([&] { return inflight() == 0; })) << inflight();
  const RawResponse served = exchange(server.port(), walk);
  EXPECT_EQ(served.status, 200);
  EXPECT_FALSE(served.header("X-Motion-Frames").empty());
  EXPECT_EQ(server.stop(), 0);
}

// GET /metrics says where the memory is: resident size, and malloc's heap holding at least the
// models' weights (their checkpoint files' size, near enough).
TEST(Hardening, MetricsShowTheResidentSizeAndTheHeap) {
  ServerProcess& server = hardened_server();
  const std::string metrics = metrics_text(server);
  const double resident = sample(metrics, "motionstyle_process_resident_bytes");
  const double in_use = sample(metrics, "motionstyle_heap_in_use_bytes");
  const double mapped = sample(metrics, "motionstyle_heap_mapped_bytes");
  const double free_kept = sample(metrics, "motionstyle_heap_free_bytes");
  double weights = 0;
  for (const char* model : {"transfer_net", "manifold", "contact_net", "style_classifier"}) {
    std::ifstream file(source_path(std::string("models/default/") + model + ".ckpt"), std::ios::ate | std::ios::binary);
    weights += static_cast<double>(file.tellg());
  }
  EXPECT_NEAR(resident, resident_kb(server.pid()) * 1024.0, 64e6);
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer's allocator stands in for glibc's, whose statistics then read zero.
  GTEST_SKIP() << "malloc statistics are glibc's; this build allocates through AddressSanitizer";
#endif
  EXPECT_GT(in_use, 0.5 * weights);
  EXPECT_LT(in_use, resident);
  EXPECT_GE(mapped, 0);
  EXPECT_LE(mapped, in_use);
  EXPECT_GE(free_kept, 0);
  EXPECT_NE(metrics.find("# TYPE motionstyle_heap_free_bytes gauge"), std::string::npos);
}

TEST(Hardening, AChunkedBodyPastTheLimitGets413AtOnceWithBoundedMemory) {
  ServerProcess& server = hardened_server();
  const long rss_before = resident_kb(server.pid());
  RawConnection c(server.port());
  ASSERT_TRUE(c.connected());
  c.send("POST /transfer HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\n");
  const std::string chunk = "10000\r\n" + std::string(0x10000, ' ') + "\r\n";
  size_t sent = 0;
  // 400 MiB if nothing stopped it; the server answers once 2 MiB have arrived. Like curl, the
  // client stops sending once an answer is there.
  for (int i = 0; i < 6400 && !c.readable() && c.send(chunk); ++i) sent += chunk.size();
  const RawResponse r = c.read_response(5s);
  EXPECT_EQ(r.status, 413);
  EXPECT_FALSE(r.header("X-Request-Id").empty());
  EXPECT_LT(sent, 64u << 20);
  EXPECT_LT(resident_kb(server.pid()) - rss_before, 32 * 1024);
}

TEST(Hardening, BadBytesInQueryHeadersOrBodyGet400AndAreCounted) {
  ServerProcess& server = hardened_server();
  const long before = counter(metrics_text(server), "transfer", 400);
  for (const std::string target : {"/transfer?style=%FF", "/transfer?style=elderly&%FF=1"}) {
    const RawResponse r = exchange(server.port(), request_text("POST", target, walk_bvh(), "text/plain"));
    EXPECT_EQ(r.status, 400) << target;
    EXPECT_EQ(r.head.find("EXCEPTION_WHAT"), std::string::npos);
    const json body = json::parse(r.body, nullptr, false);
    ASSERT_FALSE(body.is_discarded()) << r.body;
    EXPECT_EQ(body["error"]["code"], "invalid_field");
  }
  const RawResponse id = exchange(server.port(), request_text("GET", "/healthz", "", "", "X-Request-Id: \xff\r\n"));
  EXPECT_EQ(id.status, 400);
  EXPECT_EQ(json::parse(id.body)["error"]["field"], "X-Request-Id");
  std::string stray = walk_bvh();
  stray.insert(stray.find("Frame Time"), "\xff\xfe ");
  const RawResponse bvh = exchange(server.port(), request_text("POST", "/transfer?style=elderly", stray, "text/plain"));
  EXPECT_EQ(bvh.status, 422);
  const json message = json::parse(bvh.body, nullptr, false);
  ASSERT_FALSE(message.is_discarded());
  EXPECT_NE(message["error"]["message"].get<std::string>().find("line"), std::string::npos);
  EXPECT_EQ(counter(metrics_text(server), "transfer", 400), before + 2);
}

TEST(Hardening, NonFiniteAndHugeValuesGet422NamingTheEntry) {
  ServerProcess& server = hardened_server();
  json motion = walk_arrays();
  motion["frames"][3][7] = -1e308;
  auto client = server.client();
  auto transfer = client->Post("/transfer", json({{"content", motion}, {"style", {{"name", "elderly"}}}}).dump(), "application/json");
  ASSERT_TRUE(transfer);
  EXPECT_EQ(transfer->status, 422);
  EXPECT_EQ(json::parse(transfer->body)["error"]["field"], "content.frames[3][7]");
  auto metrics = client->Post("/metrics", json({{"motion", motion}}).dump(), "application/json");
  ASSERT_TRUE(metrics);
  EXPECT_EQ(metrics->status, 422);
  EXPECT_EQ(json::parse(metrics->body)["error"]["field"], "motion.frames[3][7]");
}

TEST(Hardening, ContactIntegersAreNotTruncated) {
  json contacts = json::array({{4294967297ULL, 4294967296ULL}});
  const json body = {{"motion", {{"bvh", walk_bvh()}}}, {"contacts", contacts}};
  auto r = hardened_server().client()->Post("/edit-contacts", body.dump(), "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_EQ(json::parse(r->body)["error"]["field"], "contacts[0][0]");
}

TEST(Hardening, ErrorsQuoteOnlyAShortPrefixOfTheInput) {
  const std::string key(1 << 20, 'k');
  auto r = hardened_server().client()->Post("/transfer", "{\"" + key + "\": 1}", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_LT(r->body.size(), 1024u);
}

TEST(Hardening, AFormBodyGets415SayingWhatIsAccepted) {
  const std::string form(20000, 'a');
  auto r = hardened_server().client()->Post("/transfer", form, "application/x-www-form-urlencoded");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 415);
  EXPECT_NE(json::parse(r->body)["error"]["message"].get<std::string>().find("application/json"), std::string::npos);
}

TEST(Hardening, PipelinedRequestsAreEachAnsweredInOrder) {
  RawConnection c(hardened_server().port());
  ASSERT_TRUE(c.connected());
  c.send(request_text("GET", "/healthz") + request_text("POST", "/transfer?style=elderly", walk_bvh(), "text/plain") +
         request_text("GET", "/readyz"));
  const RawResponse a = c.read_response(), b = c.read_response(), d = c.read_response();
  EXPECT_EQ(a.status, 200);
  EXPECT_NE(a.body.find("ok"), std::string::npos);
  EXPECT_EQ(b.status, 200);
  EXPECT_FALSE(b.header("X-Motion-Frames").empty());
  EXPECT_EQ(d.status, 200);
  EXPECT_NE(d.body.find("ready"), std::string::npos);
}

TEST(Hardening, EveryAnswerIsCountedAndCarriesARequestId) {
  ServerProcess& server = hardened_server();
  metrics_text(server);
  EXPECT_GE(counter(metrics_text(server), "metrics_text", 200), 1);
  EXPECT_EQ(metrics_text(server).find("code=\"-1\""), std::string::npos);
  const RawResponse missing = exchange(server.port(), request_text("GET", "/nope"));
  EXPECT_EQ(missing.status, 404);
  EXPECT_FALSE(missing.header("X-Request-Id").empty());
  const RawResponse wrong = exchange(server.port(), request_text("DELETE", "/transfer"));
  EXPECT_EQ(wrong.status, 405);
  EXPECT_EQ(wrong.header("Allow"), "POST, OPTIONS");
  EXPECT_FALSE(wrong.header("X-Request-Id").empty());
  const std::string metrics = metrics_text(server);
  EXPECT_GE(counter(metrics, "not_found", 404), 1);
  EXPECT_GE(counter(metrics, "method_not_allowed", 405), 1);
}

TEST(HardeningOverload, EveryRequestGetsAStatusAndNoConnectionIsReset) {
  ServerProcess server({"--workers", "1", "--max-queue", "2", "--max-batch", "1"});
  const std::string request = request_text("POST", "/transfer?style=elderly", walk_bvh(), "text/plain");
  std::vector<std::future<RawResponse>> answers;
  for (int i = 0; i < 32; ++i) {
    answers.push_back(std::async(std::launch::async, [&] { return exchange(server.port(), request); }));
  }
  int ok = 0, busy = 0;
  for (auto& a : answers) {
    const RawResponse r = a.get();
    ok += r.status == 200;
    if (r.status == 503) {
      ++busy;
      EXPECT_EQ(r.header("Retry-After"), "1");
    }
  }
  EXPECT_EQ(ok + busy, 32);
  EXPECT_GT(ok, 0);
  EXPECT_EQ(server.stop(), 0);
}

TEST(HardeningDrain, EveryRequestThatArrivedBeforeSigtermIsAnswered) {
  ServerProcess server({"--workers", "1", "--http-threads", "4", "--max-batch", "16"});
  const std::string request = request_text("POST", "/transfer?style=elderly", walk_bvh(), "text/plain");
  std::vector<std::unique_ptr<RawConnection>> clients;
  for (int i = 0; i < 16; ++i) {
    clients.push_back(std::make_unique<RawConnection>(server.port()));
    ASSERT_TRUE(clients.back()->connected());
    ASSERT_TRUE(clients.back()->send(request));
  }
  std::this_thread::sleep_for(200ms);
  kill(server.pid(), SIGTERM);
  int answered = 0;
  for (auto& c : clients) answered += c->read_response(120s).status == 200;
  EXPECT_EQ(answered, 16);
  EXPECT_EQ(server.stop(), 0);
}

}  // namespace
}  // namespace motionstyle::testing
