#include "client/server_pool.h"

#include <httplib.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <thread>

#include "client/arguments.h"

namespace motionstyle {
namespace {

bool retryable(int status) { return status == 0 || status == 429 || status == 502 || status == 503 || status == 504; }

std::optional<double> retry_after_of(const httplib::Result& result) {
  if (!result || !result->has_header("Retry-After")) return std::nullopt;
  const std::string value = result->get_header_value("Retry-After");
  char* end = nullptr;
  const double seconds = std::strtod(value.c_str(), &end);
  if (end == value.c_str() || seconds < 0) return std::nullopt;
  return std::min(seconds, 300.0);
}

}  // namespace

Result<std::vector<std::string>> parse_server_list(const std::string& list) {
  std::vector<std::string> servers;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = std::min(list.find(',', start), list.size());
    std::string url = list.substr(start, comma - start);
    start = comma + 1;
    url.erase(0, url.find_first_not_of(" \t"));
    url.erase(url.find_last_not_of(" \t") + 1);
    if (url.empty()) continue;
    if (url.find("://") == std::string::npos) url = "http://" + url;
    if (url.rfind("http://", 0) != 0 && url.rfind("https://", 0) != 0) {
      return Status::Error("server '" + url + "': only http:// and https:// URLs are understood");
    }
    while (url.size() > 8 && url.back() == '/') url.pop_back();
    servers.push_back(url);
  }
  if (servers.empty()) return Status::Error("no server given (--server http://HOST:PORT[,...])");
  return servers;
}

Result<ServerTarget> server_target(const Arguments& args, const std::string& fallback) {
  const char* env_server = std::getenv("MOTIONSTYLE_SERVER");
  const std::string list = args.get("--server", env_server && *env_server ? env_server : fallback);
  if (list.empty()) return Status::Error("give --server URL (or set MOTIONSTYLE_SERVER)");
  auto servers = parse_server_list(list);
  if (!servers.ok()) return servers.status();
  const char* env_key = std::getenv("MOTIONSTYLE_API_KEY");
  return ServerTarget{servers.value(), args.get("--api-key", env_key ? env_key : "")};
}

double retry_delay_seconds(int retry, std::optional<double> retry_after, const RetryPolicy& policy, std::mt19937_64& rng) {
  const double step = std::min(policy.max_seconds, policy.base_seconds * std::pow(2.0, retry));
  // Half fixed, half random: clients that failed together do not come back together.
  const double delay = step / 2 + std::uniform_real_distribution<double>(0, step / 2)(rng);
  return std::max(delay, retry_after.value_or(0.0));
}

std::string reply_error(const ServerReply& reply) {
  if (reply.status == 0) return reply.body;
  const nlohmann::json body = nlohmann::json::parse(reply.body, nullptr, false);
  std::string message = reply.server + " answered " + std::to_string(reply.status);
  if (body.is_object() && body.contains("error") && body["error"].is_object()) {
    const nlohmann::json& e = body["error"];
    if (e.contains("code") && e["code"].is_string()) message += " " + e["code"].get<std::string>();
    if (e.contains("message") && e["message"].is_string()) message += ": " + e["message"].get<std::string>();
  }
  return message;
}

ServerPool::ServerPool(std::vector<std::string> servers, std::string api_key, double timeout_seconds, RetryPolicy retry)
    : servers_(std::move(servers)), api_key_(std::move(api_key)), timeout_seconds_(timeout_seconds), retry_(retry) {}

ServerReply ServerPool::post(const std::string& path, const std::string& body, const std::string& request_id) {
  return send(false, path, body, request_id);
}

ServerReply ServerPool::get(const std::string& path) { return send(true, path, "", ""); }

ServerReply ServerPool::send(bool is_get, const std::string& path, const std::string& body,
                             const std::string& request_id) {
  thread_local std::mt19937_64 rng{std::random_device{}()};
  httplib::Headers headers;
  if (!api_key_.empty()) headers.emplace("X-API-Key", api_key_);
  if (!request_id.empty()) headers.emplace("X-Request-Id", request_id);
  size_t server = next_++ % servers_.size();
  ServerReply reply;
  for (int attempt = 0;; ++attempt) {
    reply.server = servers_[server];
    reply.attempts = attempt + 1;
    httplib::Client client(reply.server);
    const auto seconds = static_cast<time_t>(timeout_seconds_);
    client.set_connection_timeout(10, 0);
    client.set_read_timeout(seconds, static_cast<time_t>((timeout_seconds_ - seconds) * 1e6));
    client.set_write_timeout(seconds, 0);
    client.set_tcp_nodelay(true);
    auto result = is_get ? client.Get(path, headers) : client.Post(path, headers, body, "application/json");
    if (result) {
      reply.status = result->status;
      reply.body = std::move(result->body);
    } else {
      reply.status = 0;
      reply.body = reply.server + ": no answer (" + httplib::to_string(result.error()) + " error)";
      server = (server + 1) % servers_.size();  // Another server may be up.
    }
    if (!retryable(reply.status) || attempt >= retry_.retries) {
      if (reply.status == 0 && attempt > 0) reply.body += " after " + std::to_string(attempt + 1) + " tries";
      return reply;
    }
    const double wait = retry_delay_seconds(attempt, retry_after_of(result), retry_, rng);
    std::this_thread::sleep_for(std::chrono::duration<double>(wait));
  }
}

}  // namespace motionstyle
