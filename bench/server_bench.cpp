// The service under load, in one process: the engine behind the real HTTP layer on a loopback
// port, driven by closed-loop clients. Reports (bench/RESULTS.md):
//   - throughput with batching (--max-batch 16) against without (1), at concurrency 1, 4, 16;
//   - server overhead at concurrency 1 against calling the engine in-process;
//   - p50 and p99 latency at 80% of peak throughput (open loop, constant rate) and at 70% of
//     peak with Poisson arrivals (seeded);
//   - resident memory after 100 and after N requests.
// Run: build/bench/server_bench [--seconds S] [--requests N]
#include <httplib.h>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <thread>

#include "core/motion/bvh.h"
#include "core/motion/motion_import.h"
#include "core/nn/allocator.h"
#include "core/nn/threads.h"
#include "server/service.h"

namespace motionstyle::server {
namespace {

using Seconds = std::chrono::duration<double>;

long resident_kb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(p * (v.size() - 1))];
}

// A running service on 127.0.0.1:port.
struct Running {
  Service service;
  std::unique_ptr<HttpServer> http;
  std::thread thread;
  int port = 0;
  Running(std::shared_ptr<const Stylizer> stylizer, BatcherOptions options)
      : service(stylizer, options, {}), http(make_http_server(service)) {
    port = http->bind("127.0.0.1", 0);
    thread = std::thread([this] { http->run(); });
    service.set_ready(true);
  }
  ~Running() {
    http->stop();
    thread.join();
    service.drain();
  }
};

// Closed loop: `clients` threads each sending the next request when the last one answers.
std::pair<double, std::vector<double>> closed_loop(int port, const std::string& body, int clients, double seconds,
                                                   const std::string& path = "/transfer",
                                                   const std::string& content_type = "application/json") {
  std::atomic<long> done{0};
  std::vector<std::vector<double>> latencies(clients);
  const auto end = std::chrono::steady_clock::now() + Seconds(seconds);
  std::vector<std::thread> threads;
  for (int c = 0; c < clients; ++c) {
    threads.emplace_back([&, c] {
      httplib::Client client("127.0.0.1", port);
      client.set_read_timeout(60, 0);
      client.set_tcp_nodelay(true);
      while (std::chrono::steady_clock::now() < end) {
        const auto t0 = std::chrono::steady_clock::now();
        auto r = client.Post(path, body, content_type);
        if (r && r->status == 200) {
          latencies[c].push_back(Seconds(std::chrono::steady_clock::now() - t0).count());
          ++done;
        }
      }
    });
  }
  for (auto& t : threads) t.join();
  std::vector<double> all;
  for (auto& l : latencies) all.insert(all.end(), l.begin(), l.end());
  return {done / seconds, all};
}

// Send times at `rate` requests/s over `seconds`: evenly spaced, or a Poisson process.
std::vector<double> arrival_times(double rate, double seconds, bool poisson) {
  std::mt19937 rng(1);
  std::exponential_distribution<double> gap(rate);
  std::vector<double> times;
  for (double t = 0; t < seconds; t = poisson ? t + gap(rng) : (times.size() + 1) / rate) times.push_back(t);
  return times;
}

// Open loop: one request at each of `times`; latency counted from its intended send time.
std::vector<double> open_loop(int port, const std::string& body, const std::vector<double>& times) {
  const int total = static_cast<int>(times.size());
  std::vector<double> latencies(total, -1);
  const auto start = std::chrono::steady_clock::now();
  std::atomic<int> next{0};
  std::vector<std::thread> threads;
  for (int c = 0; c < 32; ++c) {
    threads.emplace_back([&] {
      httplib::Client client("127.0.0.1", port);
      client.set_read_timeout(60, 0);
      client.set_tcp_nodelay(true);
      for (int i = next++; i < total; i = next++) {
        const auto intended = start + std::chrono::duration_cast<Clock::duration>(Seconds(times[i]));
        std::this_thread::sleep_until(intended);
        auto r = client.Post("/transfer", body, "application/json");
        if (r && r->status == 200) latencies[i] = Seconds(std::chrono::steady_clock::now() - intended).count();
      }
    });
  }
  for (auto& t : threads) t.join();
  latencies.erase(std::remove(latencies.begin(), latencies.end(), -1.0), latencies.end());
  return latencies;
}

}  // namespace
}  // namespace motionstyle::server

int main(int argc, char** argv) {
  using namespace motionstyle;
  using namespace motionstyle::server;
  double seconds = 8;
  long requests = 10000;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--seconds") seconds = std::stod(argv[i + 1]);
    if (a == "--requests") requests = std::stol(argv[i + 1]);
  }
  const std::string root = MOTIONSTYLE_SOURCE_DIR;
  nn::configure_allocator();
  nn::configure_threads(1);
  spdlog::set_level(spdlog::level::warn);  // One log line per request would measure the terminal.
  auto stylizer = Stylizer::Load(root + "/models/default");
  if (!stylizer.ok()) return std::cerr << stylizer.message() << "\n", 1;
  // A 2 s clip (one window): the request size where batching across requests matters most.
  Clip clip = read_bvh_file(root + "/data/samples/dataset-2_walk_normal_001.bvh").value();
  clip.frames = 60;
  clip.values.resize(static_cast<size_t>(60) * clip.stride());
  const std::string body =
      nlohmann::json{{"content", {{"bvh", format_bvh(clip)}}}, {"style", {{"name", "elderly"}}}}.dump();
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

  std::printf("throughput, 2 s transfer, %d workers x 1 thread, %.0f s per step\n", cores, seconds);
  std::printf("| concurrency | max-batch 1 (req/s) | max-batch 16 (req/s) | ratio |\n|---|---|---|---|\n");
  double peak = 0;
  for (int concurrency : {1, 4, 16}) {
    double rates[2];
    for (int b = 0; b < 2; ++b) {
      Running r(stylizer.value(), {cores, b == 0 ? 1 : 16, 5, 256});
      closed_loop(r.port, body, concurrency, 1.0);  // Warm.
      rates[b] = closed_loop(r.port, body, concurrency, seconds).first;
    }
    peak = std::max(peak, rates[1]);
    std::printf("| %d | %.1f | %.1f | %.2fx |\n", concurrency, rates[0], rates[1], rates[1] / rates[0]);
  }

  {
    Running r(stylizer.value(), {cores, 16, 5, 256});
    // The 2 s clip, where the fixed cost of HTTP and JSON weighs most, and the whole 9 s walk.
    const Clip walk = read_bvh_file(root + "/data/samples/dataset-2_walk_normal_001.bvh").value();
    for (const Clip* c : std::vector<const Clip*>{&clip, &walk}) {
      const std::string request_body =
          nlohmann::json{{"content", {{"bvh", format_bvh(*c)}}}, {"style", {{"name", "elderly"}}}}.dump();
      closed_loop(r.port, request_body, 1, 1.0);
      const std::vector<double> latencies = closed_loop(r.port, request_body, 1, seconds).second;
      // The same clip as a BVH body with the style in the query: no JSON string round trip.
      const std::vector<double> raw =
          closed_loop(r.port, format_bvh(*c), 1, seconds, "/transfer?style=elderly", "text/plain").second;
      const TransferRequest request{{*c, {}}, {std::nullopt, "elderly"}, std::nullopt, std::nullopt, {}, 1.0};
      std::vector<double> direct;
      const auto end = std::chrono::steady_clock::now() + Seconds(seconds);
      while (std::chrono::steady_clock::now() < end) {
        const auto t0 = std::chrono::steady_clock::now();
        auto result = stylizer.value()->transfer(request);
        // The server also writes the BVH text of the result.
        if (result.ok()) (void)format_bvh(result.value().clip);
        direct.push_back(Seconds(std::chrono::steady_clock::now() - t0).count());
      }
      std::printf("\nconcurrency 1, %d frames: server p50 %.2f ms (JSON body), %.2f ms (BVH body), in-process p50 %.2f ms: "
                  "overhead %.2fx (JSON), %.2fx (BVH)\n", c->frames, 1e3 * percentile(latencies, 0.5),
                  1e3 * percentile(raw, 0.5), 1e3 * percentile(direct, 0.5),
                  percentile(latencies, 0.5) / percentile(direct, 0.5), percentile(raw, 0.5) / percentile(direct, 0.5));
      // Of the BVH body's overhead, what the server does to the clip that the engine does not:
      // parse it, import it (rig, units, up axis), and export the answer to the input's layout.
      const std::string text = format_bvh(*c);
      const auto timed = [](const auto& work) {
        std::vector<double> seconds;
        for (int i = 0; i < 200; ++i) {
          const auto t0 = std::chrono::steady_clock::now();
          work();
          seconds.push_back(Seconds(std::chrono::steady_clock::now() - t0).count());
        }
        return 1e3 * percentile(seconds, 0.5);
      };
      const double parse_ms = timed([&] { (void)parse_bvh(text); });
      const ImportedClip imported = import_clip(*c).value();
      const double import_ms = timed([&] { (void)import_clip(*c); });
      const double export_ms = timed([&] { (void)export_clip(imported.clip, imported.report); });
      std::printf("  of which, per request: parsing the %zu-byte body %.2f ms, importing %.2f ms, exporting %.2f ms\n",
                  text.size(), parse_ms, import_ms, export_ms);
    }
    const std::vector<double> at80 = open_loop(r.port, body, arrival_times(0.8 * peak, seconds, false));
    std::printf("open loop at 80%% of peak (%.1f req/s): p50 %.1f ms, p99 %.1f ms (%zu answered)\n", 0.8 * peak,
                1e3 * percentile(at80, 0.5), 1e3 * percentile(at80, 0.99), at80.size());
    const std::vector<double> poisson = open_loop(r.port, body, arrival_times(0.7 * peak, 2 * seconds, true));
    std::printf("open loop at 70%% of peak, Poisson (%.1f req/s): p50 %.1f ms, p99 %.1f ms, p99/p50 %.2fx (%zu answered)\n",
                0.7 * peak, 1e3 * percentile(poisson, 0.5), 1e3 * percentile(poisson, 0.99),
                percentile(poisson, 0.99) / percentile(poisson, 0.5), poisson.size());
  }

  {
    Running r(stylizer.value(), {cores, 16, 5, 256});
    httplib::Client client("127.0.0.1", r.port);
    client.set_tcp_nodelay(true);
    long after_100 = 0;
    for (long i = 1; i <= requests; ++i) {
      client.Post("/transfer", body, "application/json");
      if (i == 100) after_100 = resident_kb();
    }
    const long after_all = resident_kb();
    std::printf("\nresident memory: %ld kB after 100 requests, %ld kB after %ld (%.1f%% more)\n", after_100, after_all,
                requests, 100.0 * (after_all - after_100) / after_100);
  }
  return 0;
}
