#include "server/config.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <thread>

#include "core/stylize/limits.h"

namespace motionstyle::server {

const char* kServerUsage =
    "usage: motionstyle-server [--host 127.0.0.1] [--port 8080] [--models models/default] [--workers N]\n"
    "                          [--threads N] [--max-batch N] [--max-delay-ms MS] [--max-queue N]\n"
    "                          [--max-body-mb N] [--max-inflight-mb N] [--request-timeout-ms MS]\n"
    "                          [--api-key-file FILE] [--http-threads N] [--header-timeout-ms MS]\n"
    "                          [--body-timeout-ms MS] [--max-connections N]\n"
    "                          [--cors-origins ORIGIN[,ORIGIN...] | '*'] [--web-dir web/dist]\n"
    "                          [--precision fp32|bf16|auto] [--refine-steps N]\n"
    "  Every flag can also be set as an environment variable: --max-batch is MOTIONSTYLE_MAX_BATCH.\n"
    "  MOTIONSTYLE_API_KEYS may hold comma-separated keys; --api-key-file one key per line.\n"
    "  Defaults: workers = cores, threads = 1 per worker, max-batch 16 windows, max-delay-ms 5,\n"
    "  max-queue 64 requests, max-body-mb 64 (larger bodies: 413), max-inflight-mb min(1024,\n"
    "  8 x max-body-mb) (request bodies held at once across connections, each counted at its\n"
    "  declared length; a body that would pass it: 503), request-timeout-ms 60000 (then\n"
    "  504), http-threads 128 (requests handled at once; idle connections take none),\n"
    "  header-timeout-ms 10000 and body-timeout-ms 60000 (to receive a request's headers, then its\n"
    "  body; then 408), max-connections 4096 (open at once; beyond, 503). cors-origins: the\n"
    "  browser origins (scheme://host[:port]) whose pages may call the API, or '*'; default none:\n"
    "  a request with another Origin than the server's own gets 403. web-dir: the built page\n"
    "  served at GET / (scripts/setup.sh builds it); where it is absent, the API alone.\n"
    "  precision: the networks' arithmetic, default fp32; bf16 poses the body (the manifold's\n"
    "  batches of 4+ windows) under bfloat16 autocast, faster where the CPU has AVX512-BF16 or\n"
    "  AMX, with contacts and paths still decided in fp32 (answers move by under 1 mm on\n"
    "  average, bench/RESULTS.md); auto takes bf16 where the CPU has it natively.\n"
    "  refine-steps: default 120; where the style is given as a clip of the same kind of motion as\n"
    "  the content, the answer's posture is fitted toward that clip's for this many steps (a clip\n"
    "  of a style the model never learnt then acts; about 1.5 s more per 3 s clip); 0: off.\n";

namespace {

std::string environment_name(const std::string& flag) {
  std::string name = "MOTIONSTYLE_";
  for (char c : flag.substr(2)) name += c == '-' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return name;
}

Result<int> to_int(const std::string& flag, const std::string& text, int min, int max) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0' || v < min || v > max) {
    return Status::Error(flag + ": '" + text + "' is not a whole number in [" + std::to_string(min) + ", " +
                         std::to_string(max) + "]");
  }
  return static_cast<int>(v);
}

std::vector<std::string> split_keys(const std::string& text, char separator) {
  std::vector<std::string> keys;
  std::stringstream in(text);
  std::string key;
  while (std::getline(in, key, separator)) {
    while (!key.empty() && (key.back() == '\r' || key.back() == ' ')) key.pop_back();
    while (!key.empty() && key.front() == ' ') key.erase(key.begin());
    if (!key.empty()) keys.push_back(key);
  }
  return keys;
}

}  // namespace

Result<ServerConfig> parse_server_config(const std::vector<std::string>& args) {
  ServerConfig c;
  c.batcher.workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::map<std::string, std::string> values;
  const std::vector<std::string> flags = {"--host", "--port", "--models", "--workers", "--threads", "--max-batch",
                                          "--max-delay-ms", "--max-queue", "--max-body-mb", "--max-inflight-mb", "--request-timeout-ms",
                                          "--api-key-file", "--http-threads", "--header-timeout-ms",
                                          "--body-timeout-ms", "--max-connections", "--cors-origins", "--web-dir",
                                          "--precision", "--refine-steps"};
  for (const std::string& flag : flags) {
    if (const char* v = std::getenv(environment_name(flag).c_str())) values[flag] = v;
  }
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--help" || args[i] == "-h") return Status::Error(kServerUsage);
    if (std::find(flags.begin(), flags.end(), args[i]) == flags.end() || i + 1 >= args.size()) {
      return Status::Error("unexpected argument '" + args[i] + "'\n" + kServerUsage);
    }
    values[args[i]] = args[i + 1];
    ++i;
  }
  const std::map<std::string, std::tuple<int*, int, int>> integers = {
      {"--port", {&c.port, 0, 65535}},
      {"--workers", {&c.batcher.workers, 1, 64}},
      {"--threads", {&c.intra_op_threads, 1, 64}},
      {"--max-batch", {&c.batcher.max_batch, 1, limits::kMaxBatchWindows}},
      {"--max-delay-ms", {&c.batcher.max_delay_ms, 0, 1000}},
      {"--max-queue", {&c.batcher.max_queue, 1, 100000}},
      {"--request-timeout-ms", {&c.service.request_timeout_ms, 1, 3600000}},
      {"--http-threads", {&c.service.http_threads, 2, 4096}},
      {"--header-timeout-ms", {&c.service.header_timeout_ms, 100, 3600000}},
      {"--body-timeout-ms", {&c.service.body_timeout_ms, 100, 3600000}},
      {"--max-connections", {&c.service.max_connections, 1, 1000000}},
      {"--refine-steps", {&c.refine_steps, 0, 1000}}};
  for (const auto& [flag, target] : integers) {
    if (!values.count(flag)) continue;
    auto v = to_int(flag, values[flag], std::get<1>(target), std::get<2>(target));
    if (!v.ok()) return v.status();
    *std::get<0>(target) = v.value();
  }
  if (values.count("--max-body-mb")) {
    auto v = to_int("--max-body-mb", values["--max-body-mb"], 1, 4096);
    if (!v.ok()) return v.status();
    c.service.max_body_bytes = static_cast<size_t>(v.value()) << 20;
  }
  // Never below one body: a body the server accepts must be able to get in when it is alone.
  c.service.max_inflight_bytes = std::max(c.service.max_body_bytes, std::min(size_t{1} << 30, 8 * c.service.max_body_bytes));
  if (values.count("--max-inflight-mb")) {
    auto v = to_int("--max-inflight-mb", values["--max-inflight-mb"], 1, 1 << 20);
    if (!v.ok()) return v.status();
    c.service.max_inflight_bytes = static_cast<size_t>(v.value()) << 20;
    if (c.service.max_inflight_bytes < c.service.max_body_bytes) {
      return Status::Error("--max-inflight-mb: " + values["--max-inflight-mb"] + " is below --max-body-mb (" +
                           std::to_string(c.service.max_body_bytes >> 20) + "): a body of that size could never get in");
    }
  }
  if (values.count("--cors-origins")) {
    auto cors = CorsPolicy::Parse(values["--cors-origins"]);
    if (!cors.ok()) return cors.status();
    c.service.cors = cors.value();
  }
  if (values.count("--host")) c.host = values["--host"];
  if (values.count("--models")) c.models = values["--models"];
  if (values.count("--web-dir")) c.web_dir = values["--web-dir"];
  if (values.count("--precision")) {
    auto precision = nn::parse_precision(values["--precision"]);
    if (!precision.ok()) return Status::Error("--precision: " + precision.message());
    c.precision = precision.value();
  }
  if (const char* keys = std::getenv("MOTIONSTYLE_API_KEYS")) c.service.api_keys = split_keys(keys, ',');
  if (values.count("--api-key-file")) {
    c.api_key_file = values["--api-key-file"];
    std::ifstream in(c.api_key_file);
    if (!in) return Status::Error("--api-key-file: cannot read " + c.api_key_file);
    std::stringstream text;
    text << in.rdbuf();
    for (const std::string& k : split_keys(text.str(), '\n')) c.service.api_keys.push_back(k);
    if (c.service.api_keys.empty()) return Status::Error("--api-key-file: " + c.api_key_file + " holds no keys");
  }
  return c;
}

}  // namespace motionstyle::server
