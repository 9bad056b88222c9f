// Reading a few figures back from a server's GET /metrics (Prometheus text format), so that a
// load test can split its latency into the server's queue wait and compute time.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace motionstyle {

// The value of every unlabelled sample line ("name value"), by name. Labelled samples,
// comments and malformed lines are skipped.
std::map<std::string, double> parse_prometheus_samples(const std::string& text);

// The server-side figures a load step reports, as totals since the server started.
struct ServerCounters {
  double queue_seconds_sum = 0, queue_count = 0;      // motionstyle_queue_duration_seconds
  double compute_seconds_sum = 0, compute_count = 0;  // motionstyle_compute_duration_seconds (per batch)
  double batch_windows_sum = 0, batch_count = 0;      // motionstyle_batch_size
};

// GET /metrics of each server, summed; nullopt when one does not answer with those figures.
std::optional<ServerCounters> scrape_server_counters(const std::vector<std::string>& servers);

}  // namespace motionstyle
