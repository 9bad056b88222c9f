// The HTTP service: every route of openapi.yaml over one engine and its batching worker pool.
// Handlers parse and validate the body, hand the work to the pool and wait for it with a
// deadline; they never throw and never hand-write JSON. Every answer, errors of the connection
// layer included, carries X-Request-Id and is logged and counted once.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/stylize/stylizer.h"
#include "server/api_error.h"
#include "server/batcher.h"
#include "server/cors.h"
#include "server/http_server.h"
#include "server/prometheus.h"
#include "server/static_site.h"

namespace motionstyle::server {

struct ServiceOptions {
  size_t max_body_bytes = 64u << 20;  // Beyond this: 413, as soon as it is passed.
  // Request bodies held at once across all connections (HttpServerOptions::max_inflight_bytes);
  // a body that would pass it: 503. The flags' default is min(1 GiB, 8 x max_body_bytes).
  size_t max_inflight_bytes = 512u << 20;
  int request_timeout_ms = 60000;     // Default deadline; X-Request-Timeout-Ms lowers it.
  int header_timeout_ms = 10000;      // To receive a request's headers, from its first byte; then 408.
  int body_timeout_ms = 60000;        // To receive its body, after the headers; then 408.
  std::vector<std::string> api_keys;  // Empty: no authentication.
  // Requests handled at once. Only whole requests take a thread (idle and slow connections
  // wait in the connection layer's loop), and each waits on the batcher while it computes.
  int http_threads = 128;
  int max_connections = 4096;  // Open connections; beyond, new ones are answered 503.
  CorsPolicy cors;             // Which browser origins may call the API (off by default).
  std::shared_ptr<const StaticSite> site;  // The page at GET /; null: the API alone.
};

class Service {
 public:
  Service(std::shared_ptr<const Stylizer> stylizer, const BatcherOptions& batcher, const ServiceOptions& options);

  // The connection layer's settings for this service: limits, deadlines, threads.
  HttpServerOptions http_options() const;
  // Routes a request and fills the answer. Thread-safe; never throws.
  void handle(const HttpRequest& request, HttpResponse& response);
  // The answer to a request the connection layer refuses (408, 413, 431, 503, ...).
  HttpResponse refuse(const HttpRequest& request, const HttpParseError& error);
  // Shows the connection layer's memory budget in GET /metrics. Before the server runs.
  void export_http_stats(std::shared_ptr<const HttpServerStats> stats);

  // Runs `clip` through the engine once, then /readyz answers 200.
  Status warm_up(const Clip& clip);
  void set_ready(bool ready) { ready_ = ready; }
  // Stops taking work, finishes what is queued.
  void drain() { batcher_.stop(); }

 private:
  // Resident size and malloc's heap in GET /metrics (server/process_memory.h).
  void export_process_memory();
  using RouteHandler = std::function<void(const HttpRequest&, HttpResponse&)>;
  struct Route {
    std::string method, path;
    std::string endpoint;  // The name in logs and metrics.
    bool needs_key;
    std::vector<std::string> body_types;  // Content types a POST body may have.
    RouteHandler run;
  };

  void add_routes();
  const Route* find_route(const std::string& method, const std::string& path, std::string* out_allowed) const;
  void check_body_type(const Route& route, const HttpRequest& request) const;
  bool authorised(const HttpRequest& request) const;
  Clock::time_point deadline_of(const HttpRequest& request) const;
  // Logs and counts one answer; `message` (a refusal's reason) goes in the log line when given.
  void record(const std::string& endpoint, const std::string& id, const HttpRequest& request, int status,
              Clock::time_point start, const std::string& message = "");

  void transfer(const HttpRequest& request, HttpResponse& response);
  void interpolate(const HttpRequest& request, HttpResponse& response);
  void edit_contacts(const HttpRequest& request, HttpResponse& response);
  void project(const HttpRequest& request, HttpResponse& response);
  void measure(const HttpRequest& request, HttpResponse& response);
  void styles(HttpResponse& response) const;
  void models(HttpResponse& response) const;
  void version(HttpResponse& response) const;
  // GET of a file of the page; false when there is no such file.
  bool serve_site_file(const HttpRequest& request, HttpResponse& response) const;

  // Waits for a queued job; 503 when it could not be queued, 504 when its deadline passed.
  template <typename T>
  JobOutcome<T> await(std::optional<std::future<JobOutcome<T>>> future, Clock::time_point deadline);
  // Runs `compute` on a worker. The job owns `compute` and its result, so it may finish after
  // this caller has answered 504 and gone.
  template <typename T>
  T run_task(std::function<Result<T>()> compute, Clock::time_point deadline, const HttpRequest& request);

  std::shared_ptr<const Stylizer> stylizer_;
  ServiceOptions options_;
  MetricsRegistry metrics_;
  Batcher batcher_;
  std::atomic<bool> ready_{false};
  std::vector<Route> routes_;
};

// An HTTP server serving `service` (which must outlive it), with handle() and refuse() wired in.
std::unique_ptr<HttpServer> make_http_server(Service& service);

}  // namespace motionstyle::server
