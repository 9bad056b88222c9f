#include "client/prometheus_scrape.h"

#include <httplib.h>

#include <cstdlib>
#include <sstream>
#include <vector>

namespace motionstyle {

std::map<std::string, double> parse_prometheus_samples(const std::string& text) {
  std::map<std::string, double> samples;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] == '#' || line.find('{') != std::string::npos) continue;
    const size_t space = line.find(' ');
    if (space == std::string::npos) continue;
    const char* start = line.c_str() + space + 1;
    char* end = nullptr;
    const double value = std::strtod(start, &end);
    if (end != start) samples[line.substr(0, space)] = value;
  }
  return samples;
}

std::optional<ServerCounters> scrape_server_counters(const std::vector<std::string>& servers) {
  ServerCounters total;
  for (const std::string& server : servers) {
    httplib::Client client(server);
    client.set_connection_timeout(5, 0);
    client.set_read_timeout(10, 0);
    auto response = client.Get("/metrics");
    if (!response || response->status != 200) return std::nullopt;
    const auto samples = parse_prometheus_samples(response->body);
    const auto get = [&](const std::string& name) -> std::optional<double> {
      auto it = samples.find(name);
      return it == samples.end() ? std::nullopt : std::optional<double>(it->second);
    };
    const auto queue_sum = get("motionstyle_queue_duration_seconds_sum");
    const auto queue_count = get("motionstyle_queue_duration_seconds_count");
    if (!queue_sum || !queue_count) return std::nullopt;
    total.queue_seconds_sum += *queue_sum;
    total.queue_count += *queue_count;
    total.compute_seconds_sum += get("motionstyle_compute_duration_seconds_sum").value_or(0);
    total.compute_count += get("motionstyle_compute_duration_seconds_count").value_or(0);
    total.batch_windows_sum += get("motionstyle_batch_size_sum").value_or(0);
    total.batch_count += get("motionstyle_batch_size_count").value_or(0);
  }
  return total;
}

}  // namespace motionstyle
