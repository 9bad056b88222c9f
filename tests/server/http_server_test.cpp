// The connection layer on its own, with a handler that the test controls: how many requests it
// runs at once.
#include <gtest/gtest.h>

#include <algorithm>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "server/http_server.h"
#include "server/raw_http.h"

namespace motionstyle::server {
namespace {

// A handler that holds every request until `release()`, counting how many it holds at once.
class HoldingHandler {
 public:
  void handle(HttpResponse& response) {
    std::unique_lock<std::mutex> lock(mutex_);
    ++held_;
    most_held_ = std::max(most_held_, held_);
    changed_.notify_all();
    changed_.wait(lock, [&] { return released_; });
    --held_;
    response.set_content("done", "text/plain");
  }
  // Whether `count` requests are held at once within two seconds.
  bool wait_until_holding(int count) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, std::chrono::seconds(2), [&] { return held_ >= count; });
  }
  void release() {
    std::lock_guard<std::mutex> lock(mutex_);
    released_ = true;
    changed_.notify_all();
  }
  int most_held() {
    std::lock_guard<std::mutex> lock(mutex_);
    return most_held_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  int held_ = 0, most_held_ = 0;
  bool released_ = false;
};

// A server on a free loopback port, run on its own thread, stopped and joined on destruction.
class RunningServer {
 public:
  RunningServer(int handler_threads, HoldingHandler* handler) {
    HttpServerOptions options;
    options.handler_threads = handler_threads;
    server_ = std::make_unique<HttpServer>(
        options, [handler](const HttpRequest&, HttpResponse& response) { handler->handle(response); },
        [](const HttpRequest&, const HttpParseError&) { return HttpResponse{500, {}, ""}; });
    port_ = server_->bind("127.0.0.1", 0);
    thread_ = std::thread([this] { server_->run(); });
  }
  ~RunningServer() {
    server_->stop();
    thread_.join();
  }
  int port() const { return port_; }

 private:
  std::unique_ptr<HttpServer> server_;
  std::thread thread_;
  int port_ = -1;
};

// `count` connections, each with one GET sent.
std::vector<std::unique_ptr<testing::RawConnection>> send_requests(int port, int count) {
  std::vector<std::unique_ptr<testing::RawConnection>> connections;
  for (int i = 0; i < count; ++i) {
    connections.push_back(std::make_unique<testing::RawConnection>(port));
    EXPECT_TRUE(connections.back()->send("GET /hold HTTP/1.1\r\nHost: test\r\n\r\n"));
  }
  return connections;
}

TEST(HttpServer, StartsHandlerThreadsAsRequestsWaitForThem) {
  // It starts with a few threads; twelve requests held at once need twelve.
  HoldingHandler handler;
  const RunningServer server(16, &handler);
  ASSERT_GT(server.port(), 0);
  const auto connections = send_requests(server.port(), 12);
  EXPECT_TRUE(handler.wait_until_holding(12)) << "held at most " << handler.most_held();
  handler.release();
  for (const auto& c : connections) EXPECT_EQ(c->read_response().status, 200);
}

TEST(HttpServer, NeverRunsMoreHandlersThanItsThreadLimit) {
  HoldingHandler handler;
  const RunningServer server(3, &handler);
  ASSERT_GT(server.port(), 0);
  const auto connections = send_requests(server.port(), 8);
  EXPECT_TRUE(handler.wait_until_holding(3));
  EXPECT_FALSE(handler.wait_until_holding(4));  // The other five wait for a thread...
  handler.release();
  for (const auto& c : connections) EXPECT_EQ(c->read_response().status, 200);  // ...and are answered.
  EXPECT_EQ(handler.most_held(), 3);
}

}  // namespace
}  // namespace motionstyle::server
