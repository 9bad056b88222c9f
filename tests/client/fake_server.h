// A small in-process HTTP server on an ephemeral loopback port whose answers a test chooses
// (a fixed delay, 503s, canned bodies): for testing the client's retries, spreading and load
// reports against known behaviour.
#pragma once

#include <httplib.h>

#include <chrono>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>

namespace motionstyle::testing {

class FakeServer {
 public:
  using Handler = std::function<void(const httplib::Request&, httplib::Response&)>;

  // `post` answers every POST; GET /metrics answers `metrics_text()` when it is set.
  explicit FakeServer(Handler post, std::function<std::string()> metrics_text = nullptr) {
    server_.new_task_queue = [] { return new httplib::ThreadPool(64); };
    server_.set_tcp_nodelay(true);  // Like the real server: no delayed-ACK stalls on kept-alive connections.
    server_.Post(R"(/.*)", std::move(post));
    if (metrics_text) {
      server_.Get("/metrics", [metrics_text](const httplib::Request&, httplib::Response& res) {
        res.set_content(metrics_text(), "text/plain");
      });
    }
    port_ = server_.bind_to_any_port("127.0.0.1");
    if (port_ <= 0) throw std::runtime_error("no loopback port to bind");
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    while (!server_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ~FakeServer() {
    server_.stop();
    thread_.join();
  }

  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_); }
  int port() const { return port_; }

 private:
  httplib::Server server_;
  int port_ = 0;
  std::thread thread_;
};

}  // namespace motionstyle::testing
