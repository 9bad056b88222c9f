#include "client/load_generator.h"

#include <httplib.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <random>
#include <thread>

namespace motionstyle {
namespace {

using Clock = std::chrono::steady_clock;

// What the client threads record, shared under a lock.
struct Samples {
  std::mutex mutex;
  std::vector<double> latencies;  // Successes only.
  std::map<std::string, int> errors;
  int sent = 0;
  int started_late = 0;
  Clock::time_point last_answer{};

  void record(int status, double latency, Clock::time_point answered) {
    std::lock_guard<std::mutex> lock(mutex);
    ++sent;
    last_answer = std::max(last_answer, answered);
    if (status == 200) latencies.push_back(latency);
    else ++errors[status == 0 ? "connection" : std::to_string(status)];
  }
};

// One client connection (kept alive) to one server.
class Sender {
 public:
  Sender(const LoadTarget& target, size_t server) : target_(target), client_(target.servers[server % target.servers.size()]) {
    const auto seconds = static_cast<time_t>(target.timeout_seconds);
    client_.set_connection_timeout(10, 0);
    client_.set_read_timeout(seconds, 0);
    client_.set_write_timeout(seconds, 0);
    client_.set_keep_alive(true);
    client_.set_tcp_nodelay(true);  // Headers and body go out at once, not after a delayed ACK.
    if (!target.api_key.empty()) headers_.emplace("X-API-Key", target.api_key);
  }
  // The HTTP status, or 0 when no answer came. A kept-alive connection that the server closed
  // for idleness just as the request went out fails without an answer; every endpoint is a
  // pure computation, so it is sent once more, on a new connection, as browsers do.
  int send() {
    for (int attempt = 0;; ++attempt) {
      auto result = target_.method == "GET" ? client_.Get(target_.path, headers_)
                                            : client_.Post(target_.path, headers_, target_.body, "application/json");
      if (result) return result->status;
      const bool before_answer = result.error() == httplib::Error::Read || result.error() == httplib::Error::Write;
      if (attempt > 0 || !before_answer) return 0;
    }
  }

 private:
  const LoadTarget& target_;
  httplib::Client client_;
  httplib::Headers headers_;
};

void closed_loop(const LoadTarget& target, const LoadStep& step, Clock::time_point start, Samples* samples) {
  const Clock::time_point end = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(step.max_seconds));
  std::atomic<int> budget{step.max_requests};
  std::vector<std::thread> threads;
  for (int c = 0; c < step.concurrency; ++c) {
    threads.emplace_back([&, c] {
      Sender sender(target, static_cast<size_t>(c));
      while (Clock::now() < end && budget-- > 0) {
        const Clock::time_point sent = Clock::now();
        const int status = sender.send();
        const Clock::time_point answered = Clock::now();
        samples->record(status, std::chrono::duration<double>(answered - sent).count(), answered);
      }
    });
  }
  for (std::thread& t : threads) t.join();
}

}  // namespace

std::vector<double> arrival_times(const LoadStep& step) {
  std::vector<double> times;
  std::mt19937_64 rng(step.seed);
  std::exponential_distribution<double> gap(step.rate);
  double t = 0;
  for (int i = 0; i < step.max_requests; ++i) {
    if (t >= step.max_seconds) break;
    times.push_back(t);
    t = step.arrival == Arrival::kPoisson ? t + gap(rng) : (i + 1) / step.rate;
  }
  return times;
}

namespace {

void open_loop(const LoadTarget& target, const LoadStep& step, Clock::time_point start, const std::vector<double>& times,
               Samples* samples) {
  std::atomic<size_t> next{0};
  std::vector<std::thread> threads;
  const size_t senders = std::min<size_t>(static_cast<size_t>(std::max(1, step.max_in_flight)), times.size());
  for (size_t s = 0; s < senders; ++s) {
    threads.emplace_back([&, s] {
      Sender sender(target, s);
      for (size_t i = next++; i < times.size(); i = next++) {
        const Clock::time_point intended =
            start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(times[i]));
        std::this_thread::sleep_until(intended);
        if (Clock::now() - intended > std::chrono::milliseconds(5)) {
          std::lock_guard<std::mutex> lock(samples->mutex);
          ++samples->started_late;
        }
        const int status = sender.send();
        const Clock::time_point answered = Clock::now();
        samples->record(status, std::chrono::duration<double>(answered - intended).count(), answered);
      }
    });
  }
  for (std::thread& t : threads) t.join();
}

std::optional<double> mean_of_delta(double sum_after, double sum_before, double count_after, double count_before) {
  const double count = count_after - count_before;
  if (count <= 0) return std::nullopt;
  return (sum_after - sum_before) / count;
}

}  // namespace

double percentile(std::vector<double>& values, double p) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const size_t rank = static_cast<size_t>(std::ceil(p / 100.0 * static_cast<double>(values.size())));
  return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
}

StepReport run_load_step(const LoadTarget& target, const LoadStep& step) {
  StepReport report;
  const std::optional<ServerCounters> before = scrape_server_counters(target.servers);
  Samples samples;
  Clock::time_point start = Clock::now();
  if (step.concurrency > 0) {
    report.mode = "closed";
    report.level = step.concurrency;
    closed_loop(target, step, start, &samples);
  } else {
    report.mode = "open";
    report.level = step.rate;
    // A head start for the senders to connect, so that the first requests are not late.
    start += std::chrono::milliseconds(50);
    const std::vector<double> times = arrival_times(step);
    open_loop(target, step, start, times, &samples);
    // The rate the arrivals really had (a Poisson draw differs from its mean) over their window.
    const bool cut_by_duration = static_cast<int>(times.size()) < step.max_requests;
    const double window = cut_by_duration ? step.max_seconds : (times.empty() ? 1.0 : times.back() + 1.0 / step.rate);
    report.offered_rate = static_cast<double>(times.size()) / window;
  }
  report.seconds = std::max(1e-9, std::chrono::duration<double>(samples.last_answer - start).count());
  report.sent = samples.sent;
  report.ok = static_cast<int>(samples.latencies.size());
  report.errors = samples.errors;
  report.started_late = samples.started_late;
  // A closed loop offers what it gets answered; an open loop offers its arrivals whatever happens.
  if (step.concurrency > 0) report.offered_rate = report.sent / report.seconds;
  report.achieved_rate = report.ok / report.seconds;
  if (!samples.latencies.empty()) {
    double sum = 0;
    for (double l : samples.latencies) sum += l;
    report.mean = sum / static_cast<double>(samples.latencies.size());
    report.p50 = percentile(samples.latencies, 50);
    report.p90 = percentile(samples.latencies, 90);
    report.p95 = percentile(samples.latencies, 95);
    report.p99 = percentile(samples.latencies, 99);
    report.max = samples.latencies.back();
  }
  const std::optional<ServerCounters> after = scrape_server_counters(target.servers);
  if (before && after) {
    report.server_queue_seconds = mean_of_delta(after->queue_seconds_sum, before->queue_seconds_sum, after->queue_count,
                                                before->queue_count);
    report.server_compute_seconds = mean_of_delta(after->compute_seconds_sum, before->compute_seconds_sum,
                                                  after->compute_count, before->compute_count);
    report.server_batch_windows = mean_of_delta(after->batch_windows_sum, before->batch_windows_sum, after->batch_count,
                                                before->batch_count);
  }
  return report;
}

}  // namespace motionstyle
