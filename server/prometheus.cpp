#include "server/prometheus.h"

#include <cstdio>

namespace motionstyle::server {
namespace {

const std::vector<double> kSecondsBuckets = {0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1,
                                             0.25,  0.5,    1,     2.5,  5,     10,   30};
const std::vector<double> kSizeBuckets = {1, 2, 4, 8, 16, 32, 64, 128};

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}

std::string escape(const std::string& value) {
  std::string out;
  for (char c : value) {
    if (c == '\\' || c == '"') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out;
}

}  // namespace

void Histogram::observe(double value) {
  size_t i = 0;
  while (i < bounds_.size() && value > bounds_[i]) ++i;
  ++counts_[i];
  sum_ += value;
  ++count_;
}

void Histogram::render(const std::string& name, const std::string& labels, std::string* out) const {
  const std::string prefix = labels.empty() ? "" : labels + ",";
  long cumulative = 0;
  for (size_t i = 0; i < bounds_.size(); ++i) {
    cumulative += counts_[i];
    *out += name + "_bucket{" + prefix + "le=\"" + number(bounds_[i]) + "\"} " + std::to_string(cumulative) + "\n";
  }
  *out += name + "_bucket{" + prefix + "le=\"+Inf\"} " + std::to_string(count_) + "\n";
  const std::string braces = labels.empty() ? "" : "{" + labels + "}";
  *out += name + "_sum" + braces + " " + number(sum_) + "\n";
  *out += name + "_count" + braces + " " + std::to_string(count_) + "\n";
}

MetricsRegistry::MetricsRegistry(std::map<std::string, std::string> model_info)
    : model_info_(std::move(model_info)),
      queue_seconds_(kSecondsBuckets),
      compute_seconds_(kSecondsBuckets),
      batch_windows_(kSizeBuckets),
      batch_requests_(kSizeBuckets) {}

void MetricsRegistry::record_request(const std::string& endpoint, int status, double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++requests_[{endpoint, status}];
  request_seconds_.try_emplace(endpoint, kSecondsBuckets).first->second.observe(seconds);
}

void MetricsRegistry::record_queue(double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  queue_seconds_.observe(seconds);
}

void MetricsRegistry::record_compute(double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  compute_seconds_.observe(seconds);
}

void MetricsRegistry::record_batch(int windows, int requests) {
  std::lock_guard<std::mutex> lock(mutex_);
  batch_windows_.observe(windows);
  batch_requests_.observe(requests);
}

std::string MetricsRegistry::render() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::string out;
  out += "# HELP motionstyle_requests_total Requests answered, by endpoint and HTTP status.\n";
  out += "# TYPE motionstyle_requests_total counter\n";
  for (const auto& [key, count] : requests_) {
    out += "motionstyle_requests_total{endpoint=\"" + escape(key.first) + "\",code=\"" + std::to_string(key.second) +
           "\"} " + std::to_string(count) + "\n";
  }
  out += "# HELP motionstyle_request_duration_seconds Time from request to response, by endpoint.\n";
  out += "# TYPE motionstyle_request_duration_seconds histogram\n";
  for (const auto& [endpoint, h] : request_seconds_) {
    h.render("motionstyle_request_duration_seconds", "endpoint=\"" + escape(endpoint) + "\"", &out);
  }
  out += "# HELP motionstyle_queue_duration_seconds Time a job waited for a worker.\n";
  out += "# TYPE motionstyle_queue_duration_seconds histogram\n";
  queue_seconds_.render("motionstyle_queue_duration_seconds", "", &out);
  out += "# HELP motionstyle_compute_duration_seconds Time a batch computed.\n";
  out += "# TYPE motionstyle_compute_duration_seconds histogram\n";
  compute_seconds_.render("motionstyle_compute_duration_seconds", "", &out);
  out += "# HELP motionstyle_batch_size Windows per forward pass.\n";
  out += "# TYPE motionstyle_batch_size histogram\n";
  batch_windows_.render("motionstyle_batch_size", "", &out);
  out += "# HELP motionstyle_batch_requests Requests per forward pass.\n";
  out += "# TYPE motionstyle_batch_requests histogram\n";
  batch_requests_.render("motionstyle_batch_requests", "", &out);
  out += "# HELP motionstyle_queue_depth Jobs waiting for a worker.\n";
  out += "# TYPE motionstyle_queue_depth gauge\n";
  out += "motionstyle_queue_depth " + std::to_string(queue_depth_ ? queue_depth_() : 0) + "\n";
  out += "# HELP motionstyle_model_info The loaded model.\n";
  out += "# TYPE motionstyle_model_info gauge\n";
  std::string labels;
  for (const auto& [k, v] : model_info_) labels += (labels.empty() ? "" : ",") + k + "=\"" + escape(v) + "\"";
  out += "motionstyle_model_info{" + labels + "} 1\n";
  return out;
}

}  // namespace motionstyle::server
