// Calls to one or several motionstyle-servers: round-robin over the list, retries with
// exponential backoff and jitter on what a retry can fix (connection errors, 429, 502, 503,
// 504), honouring the server's Retry-After. Thread-safe: batch workers share one pool.
#pragma once

#include <atomic>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/motion/status.h"

namespace motionstyle {

// "http://host:port[,http://host2:port...]" (a missing scheme means http) as base URLs.
Result<std::vector<std::string>> parse_server_list(const std::string& list);

class Arguments;

// Where a command sends its requests: --server (else MOTIONSTYLE_SERVER, else `fallback`), and
// --api-key (else MOTIONSTYLE_API_KEY). Fails when no server is given and there is no fallback.
struct ServerTarget {
  std::vector<std::string> servers;
  std::string api_key;
};
Result<ServerTarget> server_target(const Arguments& args, const std::string& fallback);

struct RetryPolicy {
  int retries = 4;             // Further tries after the first.
  double base_seconds = 0.25;  // First backoff; doubles each retry.
  double max_seconds = 20.0;   // Cap of one backoff.
};

// How long to wait before retry number `retry` (0 = the first retry): an exponential step with
// half of it jittered, and never less than what the server asked for in Retry-After.
double retry_delay_seconds(int retry, std::optional<double> retry_after, const RetryPolicy& policy, std::mt19937_64& rng);

struct ServerReply {
  int status = 0;    // HTTP status; 0 when no server answered.
  std::string body;  // The response body, or why no server answered.
  std::string server;
  int attempts = 0;
};

// The message of a reply that is not 200: the server's own `error.message` (with its code and
// field) when it sent one, else the status or the connection error.
std::string reply_error(const ServerReply& reply);

class ServerPool {
 public:
  ServerPool(std::vector<std::string> servers, std::string api_key, double timeout_seconds, RetryPolicy retry = {});

  // POSTs a JSON body. Connection errors move on to the next server; the last reply is returned
  // after the retries are spent (or at once for a reply no retry can change, like 422).
  ServerReply post(const std::string& path, const std::string& body, const std::string& request_id = "");
  // GETs `path`, moving on and retrying as post does.
  ServerReply get(const std::string& path);
  const std::vector<std::string>& servers() const { return servers_; }

 private:
  // post's and get's tries: `body` empty for a GET.
  ServerReply send(bool is_get, const std::string& path, const std::string& body, const std::string& request_id);

  std::vector<std::string> servers_;
  std::string api_key_;
  double timeout_seconds_;
  RetryPolicy retry_;
  std::atomic<size_t> next_{0};
};

}  // namespace motionstyle
