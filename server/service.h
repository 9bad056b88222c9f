// The HTTP service: every route of openapi.yaml on a cpp-httplib server, over one engine and
// its batching worker pool. Handlers parse and validate the body, hand the work to the pool
// and wait for it with a deadline; they never throw and never hand-write JSON.
#pragma once

#include <httplib.h>

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "core/stylize/stylizer.h"
#include "server/batcher.h"
#include "server/prometheus.h"

namespace motionstyle::server {

struct ServiceOptions {
  size_t max_body_bytes = 64u << 20;  // Beyond this: 413.
  int request_timeout_ms = 60000;     // Default deadline; X-Request-Timeout-Ms lowers it.
  std::vector<std::string> api_keys;  // Empty: no authentication.
  // Connections served at once. cpp-httplib gives each open connection a thread, and a kept-alive
  // connection keeps it while idle, so this must exceed the clients' connections (not the cores):
  // with 8, a load test's 64 kept-alive connections waited seconds for a thread.
  int http_threads = 128;
};

class Service {
 public:
  Service(std::shared_ptr<const Stylizer> stylizer, const BatcherOptions& batcher, const ServiceOptions& options);

  // Registers the routes and handlers on `http`, and sets its connection threads and limits.
  void install(httplib::Server& http);
  // Runs `clip` through the engine once, then /readyz answers 200.
  Status warm_up(const Clip& clip);
  void set_ready(bool ready) { ready_ = ready; }
  // Stops taking work, finishes what is queued.
  void drain() { batcher_.stop(); }

 private:
  using Handler = std::function<void(const httplib::Request&, httplib::Response&)>;
  Handler wrap(const std::string& endpoint, bool needs_key, Handler handler);
  bool authorised(const httplib::Request& request) const;
  Clock::time_point deadline_of(const httplib::Request& request) const;

  void transfer(const httplib::Request& request, httplib::Response& response);
  void interpolate(const httplib::Request& request, httplib::Response& response);
  void edit_contacts(const httplib::Request& request, httplib::Response& response);
  void project(const httplib::Request& request, httplib::Response& response);
  void measure(const httplib::Request& request, httplib::Response& response);
  void styles(httplib::Response& response) const;
  void models(httplib::Response& response) const;

  // Waits for a queued job; 503 when it could not be queued, 504 when its deadline passed.
  template <typename T>
  JobOutcome<T> await(std::optional<std::future<JobOutcome<T>>> future, Clock::time_point deadline);

  std::shared_ptr<const Stylizer> stylizer_;
  ServiceOptions options_;
  MetricsRegistry metrics_;
  Batcher batcher_;
  std::atomic<bool> ready_{false};
};

}  // namespace motionstyle::server
