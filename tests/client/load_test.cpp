// The load generator's report against a fake server with a known, fixed delay and known
// server-side figures in its GET /metrics.
#include "client/load_generator.h"

#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <thread>

#include "client_process.h"
#include "fake_server.h"
#include "server/server_process.h"

namespace motionstyle::testing {
namespace {

constexpr double kDelay = 0.040;  // Seconds each answer takes.

// Answers after kDelay; every `fail_every`-th request (when > 0) gets 503. GET /metrics reports
// 5 ms of queue and 30 ms of compute per request, 4 windows per batch.
class DelayServer {
 public:
  explicit DelayServer(int fail_every = 0)
      : server_(
            [this, fail_every](const httplib::Request&, httplib::Response& res) {
              const int n = ++calls_;
              std::this_thread::sleep_for(std::chrono::duration<double>(kDelay));
              if (fail_every > 0 && n % fail_every == 0) {
                res.status = 503;
                res.set_content(R"({"error": {"code": "overloaded", "message": "busy"}})", "application/json");
                return;
              }
              res.set_content("{}", "application/json");
            },
            [this] {
              const int n = calls_;
              return "# TYPE motionstyle_queue_duration_seconds histogram\n"
                     "motionstyle_queue_duration_seconds_bucket{le=\"0.01\"} " + std::to_string(n) + "\n"
                     "motionstyle_queue_duration_seconds_sum " + std::to_string(0.005 * n) + "\n"
                     "motionstyle_queue_duration_seconds_count " + std::to_string(n) + "\n"
                     "motionstyle_compute_duration_seconds_sum " + std::to_string(0.030 * n) + "\n"
                     "motionstyle_compute_duration_seconds_count " + std::to_string(n) + "\n"
                     "motionstyle_batch_size_sum " + std::to_string(4 * n) + "\n"
                     "motionstyle_batch_size_count " + std::to_string(n) + "\n";
            }) {}
  LoadTarget target() const {
    LoadTarget t;
    t.servers = {server_.url()};
    t.body = "{}";
    return t;
  }
  int calls() const { return calls_; }

 private:
  std::atomic<int> calls_{0};
  FakeServer server_;
};

TEST(Load, ClosedLoopLatencyAndThroughputFollowTheServersDelay) {
  DelayServer server;
  for (int concurrency : {1, 4}) {
    LoadStep step;
    step.concurrency = concurrency;
    step.max_requests = 12 * concurrency;
    const StepReport r = run_load_step(server.target(), step);
    EXPECT_EQ(r.mode, "closed");
    EXPECT_EQ(r.sent, 12 * concurrency);
    EXPECT_EQ(r.ok, r.sent);
    EXPECT_TRUE(r.errors.empty());
    EXPECT_GE(r.p50, kDelay);
    EXPECT_LT(r.p50, kDelay * 1.75) << "concurrency " << concurrency;
    EXPECT_GE(r.max, r.p99);
    EXPECT_GE(r.p99, r.p95);
    EXPECT_GE(r.p95, r.p90);
    EXPECT_GE(r.p90, r.p50);
    // Each client finishes at most one request per delay.
    EXPECT_LE(r.achieved_rate, concurrency / kDelay * 1.02);
    EXPECT_GT(r.achieved_rate, concurrency / kDelay * 0.5);
    ASSERT_TRUE(r.server_queue_seconds && r.server_compute_seconds && r.server_batch_windows);
    EXPECT_NEAR(*r.server_queue_seconds, 0.005, 1e-4);
    EXPECT_NEAR(*r.server_compute_seconds, 0.030, 1e-4);
    EXPECT_NEAR(*r.server_batch_windows, 4.0, 1e-6);
  }
}

TEST(Load, OpenLoopSendsAtItsRateAndCountsLatencyFromTheIntendedTime) {
  DelayServer server;
  LoadStep step;
  step.rate = 50;
  step.max_seconds = 0.6;
  const StepReport r = run_load_step(server.target(), step);
  EXPECT_EQ(r.mode, "open");
  EXPECT_EQ(r.sent, 30);  // 0.6 s at 50 per second.
  EXPECT_DOUBLE_EQ(r.offered_rate, 50.0);
  EXPECT_GE(r.p50, kDelay);
  EXPECT_LT(r.p50, kDelay * 1.75);
  EXPECT_NEAR(r.achieved_rate, 50.0, 15.0);
}

TEST(Load, AnOpenLoopThatOutrunsItsSendersCountsTheWaitInTheLatency) {
  DelayServer server;
  LoadStep step;
  step.rate = 100;  // One request every 10 ms, but one sender that needs 40 ms for each.
  step.max_requests = 10;
  step.max_in_flight = 1;
  const StepReport r = run_load_step(server.target(), step);
  EXPECT_EQ(r.sent, 10);
  EXPECT_GE(r.started_late, 8);
  // The last request was due at 90 ms and answered after ~400 ms: its latency shows the backlog.
  EXPECT_GT(r.max, 0.25);
  EXPECT_LT(r.achieved_rate, 1 / kDelay * 1.05);
}

TEST(Load, PoissonArrivalsAverageTheirRate) {
  DelayServer server;
  LoadStep step;
  step.rate = 80;
  step.max_seconds = 1.0;
  step.arrival = Arrival::kPoisson;
  step.seed = 3;
  const StepReport r = run_load_step(server.target(), step);
  EXPECT_NEAR(r.sent, 80, 30);
  EXPECT_NEAR(r.offered_rate, r.sent / 1.0, 1e-9);
}

TEST(Load, ConstantArrivalsAreEvenlySpacedAndPoissonOnesExponential) {
  LoadStep step;
  step.rate = 50;
  step.max_seconds = 1000;  // The request count bounds both.
  step.max_requests = 2000;
  const std::vector<double> even = arrival_times(step);
  ASSERT_EQ(even.size(), 2000u);
  for (size_t i = 1; i < even.size(); ++i) ASSERT_NEAR(even[i] - even[i - 1], 0.02, 1e-12);
  step.arrival = Arrival::kPoisson;
  const std::vector<double> poisson = arrival_times(step);
  ASSERT_EQ(poisson.size(), 2000u);
  double sum = 0, squares = 0;
  for (size_t i = 1; i < poisson.size(); ++i) {
    const double gap = poisson[i] - poisson[i - 1];
    sum += gap;
    squares += gap * gap;
  }
  const double n = static_cast<double>(poisson.size() - 1), mean = sum / n;
  EXPECT_NEAR(mean, 0.02, 0.002);
  // An exponential's standard deviation equals its mean.
  EXPECT_NEAR(std::sqrt(squares / n - mean * mean) / mean, 1.0, 0.1);
  step.seed = 2;
  EXPECT_NE(arrival_times(step), poisson);
}

TEST(Load, ErrorsAreCountedByStatusAndKeptOutOfTheLatency) {
  DelayServer server(4);
  LoadStep step;
  step.concurrency = 2;
  step.max_requests = 20;
  const StepReport r = run_load_step(server.target(), step);
  EXPECT_EQ(r.sent, 20);
  EXPECT_EQ(r.errors.at("503"), 5);
  EXPECT_EQ(r.ok, 15);

  LoadTarget nowhere;
  nowhere.servers = {"http://127.0.0.1:1"};
  step.max_requests = 3;
  const StepReport down = run_load_step(nowhere, step);
  EXPECT_EQ(down.errors.at("connection"), 3);
  EXPECT_EQ(down.ok, 0);
  EXPECT_FALSE(down.server_queue_seconds.has_value());
}

TEST(Load, TheCommandWritesOneCsvRowPerStep) {
  DelayServer server;
  const std::string dir = scratch_dir();
  std::ofstream(dir + "/body.json") << "{}";
  ASSERT_EQ(run_client({"load", "--server", server.target().servers[0], "--concurrency", "1,2", "--requests", "6", "--body",
                        dir + "/body.json", "--csv", dir + "/load.csv"},
                       dir + "/load.out", dir + "/load.err"), 0)
      << read_text(dir + "/load.err");
  const std::string csv = read_text(dir + "/load.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "mode,level,offered_per_s,achieved_per_s,sent,ok,errors,started_late,p50_ms,p90_ms,p95_ms,p99_ms,max_ms,"
            "mean_ms,server_queue_ms,server_compute_ms,server_batch_windows");
  EXPECT_NE(csv.find("\nclosed,1,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nclosed,2,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",6,6,-,0,"), std::string::npos) << csv;  // Sent, ok, no errors, none late.
  EXPECT_NE(read_text(dir + "/load.out").find("achieved/s"), std::string::npos);
}

TEST(Load, PercentilesAreNearestRank) {
  std::vector<double> v = {5, 1, 4, 2, 3, 6, 7, 8, 9, 10};
  EXPECT_EQ(percentile(v, 50), 5);
  EXPECT_EQ(percentile(v, 90), 9);
  EXPECT_EQ(percentile(v, 99), 10);
  EXPECT_EQ(percentile(v, 0), 1);
  std::vector<double> empty;
  EXPECT_EQ(percentile(empty, 50), 0);
}

}  // namespace
}  // namespace motionstyle::testing
