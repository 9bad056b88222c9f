// `motionstyle load`: drives servers with one request shape and measures what they sustain.
// Closed loop: N clients, each sending its next request when the last one is answered.
// Open loop: requests at a constant or Poisson rate whatever the server does, with latency
// counted from each request's intended send time, so a slow server cannot hide its queue by
// slowing the load down (coordinated omission).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "client/prometheus_scrape.h"

namespace motionstyle {

struct LoadTarget {
  std::vector<std::string> servers;  // Requests go round-robin.
  std::string api_key;
  std::string method = "POST";  // POST with `body`, or GET.
  std::string path = "/transfer";
  std::string body;
  double timeout_seconds = 60;
};

enum class Arrival { kConstant, kPoisson };

// One step of a run: a concurrency (closed loop) or a rate (open loop), bounded by a request
// count and a duration, whichever comes first.
struct LoadStep {
  int concurrency = 0;     // > 0: closed loop with this many clients.
  double rate = 0;         // > 0: open loop, requests per second.
  Arrival arrival = Arrival::kConstant;
  int max_requests = 200;
  double max_seconds = 10;
  int max_in_flight = 64;  // Open loop: senders; beyond this requests start late (and count it).
  unsigned seed = 1;       // Poisson arrivals.
};

struct StepReport {
  std::string mode;  // "closed" or "open".
  double level = 0;  // Concurrency or rate.
  int sent = 0;
  int ok = 0;
  std::map<std::string, int> errors;  // By HTTP status, or "connection".
  double seconds = 0;                 // From the first intended send to the last answer.
  double offered_rate = 0;            // Requests per second asked for.
  double achieved_rate = 0;           // Successful answers per second.
  int started_late = 0;               // Open loop: sent more than 5 ms after their time.
  // Latency of successful requests, in seconds: from the intended send time.
  double p50 = 0, p90 = 0, p95 = 0, p99 = 0, max = 0, mean = 0;
  // The server's own view over the step (from GET /metrics), when it gave one.
  std::optional<double> server_queue_seconds;    // Mean wait of a job for a worker.
  std::optional<double> server_compute_seconds;  // Mean time of one forward pass (a batch).
  std::optional<double> server_batch_windows;    // Mean windows per pass.
};

StepReport run_load_step(const LoadTarget& target, const LoadStep& step);

// An open-loop step's intended send times, in seconds from its start, within its bounds:
// every 1/rate, or exponential gaps of mean 1/rate from `seed`.
std::vector<double> arrival_times(const LoadStep& step);

// The nearest-rank percentile `p` (0..100) of `values`, sorted in place; 0 when empty.
double percentile(std::vector<double>& values, double p);

// The command: `motionstyle load --server URL (--concurrency 1,4,16 | --rate R --duration S) ...`.
int run_load(const std::vector<std::string>& args);

}  // namespace motionstyle
