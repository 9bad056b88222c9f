// motionstyle-server: the engine behind HTTP/JSON (docs/design.md §6). Loads the models,
// warms them up, then serves; SIGTERM or SIGINT stop new connections, finish what is in
// flight and exit 0.
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <malloc.h>
#include <sys/resource.h>

#include <atomic>
#include <chrono>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <thread>

#include "core/motion/bvh.h"
#include "core/nn/allocator.h"
#include "core/nn/threads.h"
#include "server/config.h"
#include "server/service.h"
#include "server/startup_timeline.h"

namespace {

std::atomic<bool> stop_requested{false};

void on_signal(int) { stop_requested = true; }

// Each connection is a descriptor: allow as many as the hard limit does (often 1024 soft).
void raise_open_file_limit() {
  rlimit limit{};
  if (getrlimit(RLIMIT_NOFILE, &limit) == 0 && limit.rlim_cur < limit.rlim_max) {
    limit.rlim_cur = limit.rlim_max;
    setrlimit(RLIMIT_NOFILE, &limit);
  }
}

// A stop asked for before the server was ready: nothing was accepted for work, so nothing is lost.
int stopped_before_ready() {
  spdlog::info("\"message\":\"stopped before ready\"");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace motionstyle;
  using namespace motionstyle::server;
  StartupTimeline startup;
  // First of all: as PID 1 in a container a signal without a handler is ignored, so a stop
  // while the models load would wait for the runtime's kill (exit 137).
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  // glibc gives each thread that allocates an arena of its own (up to 8 per core); with one
  // thread per connection that is memory that grows with the number of connections seen.
  mallopt(M_ARENA_MAX, 2);
  auto config = parse_server_config(std::vector<std::string>(argv + 1, argv + argc));
  if (!config.ok()) {
    std::cerr << config.message() << (config.message().back() == '\n' ? "" : "\n");
    return 2;
  }
  const ServerConfig& c = config.value();
  spdlog::set_pattern(R"({"time":"%Y-%m-%dT%H:%M:%S.%fZ","level":"%l",%v})", spdlog::pattern_time_type::utc);
  nn::configure_allocator();
  nn::configure_threads(c.intra_op_threads);

  StylizerOptions engine;
  engine.max_batch = c.batcher.max_batch;
  engine.precision = c.precision;
  engine.refinement.steps = c.refine_steps;
  auto stylizer = Stylizer::Load(c.models, engine);
  if (!stylizer.ok()) {
    spdlog::error("\"message\":\"{}\"", stylizer.message());
    std::cerr << "motionstyle-server: " << stylizer.message() << "\n";
    return 1;
  }
  startup.mark("models");
  if (stop_requested) return stopped_before_ready();
  raise_open_file_limit();
  ServiceOptions service_options = c.service;
  if (auto site = StaticSite::Load(c.web_dir); site.ok()) {
    service_options.site = site.value();
  } else {
    const auto quoted = [](const std::string& text) {
      return nlohmann::json(text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    };
    spdlog::info("\"message\":{}", quoted("no page to serve at GET / (" + site.message() + "): the API alone"));
  }
  startup.mark("site");
  Service service(stylizer.value(), c.batcher, service_options);
  startup.mark("workers");
  const std::unique_ptr<HttpServer> http = make_http_server(service);
  const int port = http->bind(c.host, c.port);
  if (port < 0) {
    std::cerr << "motionstyle-server: cannot listen on " << c.host << ":" << c.port << ": " << std::strerror(errno) << "\n";
    return 1;
  }
  // Connections are accepted (and queue in the kernel's backlog) from here on, while warming up.
  std::thread server([&] { http->run(); });
  startup.mark("listen");
  // Ready only once a real request has gone through every network.
  const std::string warm_clip = (std::filesystem::path(c.models) / "styles" / (stylizer.value()->style_names().front() + ".bvh")).string();
  auto clip = read_bvh_file(warm_clip);
  const Status warm = clip.ok() ? service.warm_up(clip.value()) : clip.status();
  if (!warm.ok()) {
    std::cerr << "motionstyle-server: " << warm.message() << "\n";
    http->stop();
    server.join();
    return 1;
  }
  startup.mark("warm_up");
  std::cout << "listening on http://" << c.host << ":" << port << " (" << c.batcher.workers << " workers x "
            << c.intra_op_threads << " threads, max batch " << c.batcher.max_batch << " windows, "
            << nn::precision_name(stylizer.value()->options().precision) << ")" << std::endl;
  spdlog::info("\"message\":\"ready\",\"port\":{},\"precision\":\"{}\",\"startup\":{}", port,
               nn::precision_name(stylizer.value()->options().precision), startup.json());
  // A stop during the warm-up falls straight through to the drain.
  while (!stop_requested) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  // Drain: no new connections; every request whose bytes have arrived is answered.
  service.set_ready(false);
  http->stop();
  server.join();
  service.drain();
  spdlog::info("\"message\":\"stopped\"");
  return 0;
}
