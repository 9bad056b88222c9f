#include "server/service.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <random>

#include "core/motion/bvh.h"
#include "core/motion/message_text.h"
#include "core/motion/resample.h"
#include "core/stylize/quality_report.h"
#include "server/build_info.h"
#include "server/json_fields.h"
#include "server/motion_codec.h"
#include "server/process_memory.h"
#include "server/request_headers.h"
#include "server/request_parsing.h"

namespace motionstyle::server {
namespace {

using nlohmann::json;

constexpr const char* kJson = "application/json";

// Bodies and logs never fail on bytes that are not UTF-8: they are replaced.
std::string dump(const json& value) { return value.dump(-1, ' ', false, json::error_handler_t::replace); }

void send_json(HttpResponse& response, int status, const json& body) {
  response.status = status;
  response.set_content(dump(body), kJson);
}

void send_error(HttpResponse& response, const ApiError& e) {
  if (e.kind == ErrorKind::kOverloaded || e.kind == ErrorKind::kNotReady) response.set_header("Retry-After", "1");
  // Messages quote input only in part, but a bound here keeps every answer small whatever a
  // message holds.
  std::string message = e.what();
  if (message.size() > 1024) message = message.substr(0, 1024) + "...";
  json error = {{"code", error_code(e.kind)}, {"message", message}};
  if (!e.field.empty()) error["field"] = e.field.substr(0, 256);
  send_json(response, e.status(), {{"error", error}});
}

std::string new_request_id() {
  thread_local std::mt19937_64 rng{std::random_device{}()};
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(rng()));
  return buffer;
}

// Equal strings compare in a time that depends on their length only.
bool constant_time_equal(const std::string& a, const std::string& b) {
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  for (size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i % std::max<size_t>(1, b.size())]);
  return diff == 0;
}

// The media type of a Content-Type header, lower case, without parameters.
std::string media_type(const HttpRequest& request) {
  std::string type = request.get_header_value("Content-Type");
  type = type.substr(0, type.find(';'));
  while (!type.empty() && type.back() == ' ') type.pop_back();
  std::transform(type.begin(), type.end(), type.begin(), [](unsigned char c) { return std::tolower(c); });
  return type;
}

// A raw body: the file itself with the options in the query string, BVH text (text/plain or
// application/octet-stream) or glTF (model/gltf-binary, model/gltf+json). It skips the JSON
// string round trip of the clip, the largest cost outside the networks (bench/RESULTS.md).
enum class RawBody { kNone, kBvh, kGltf };

RawBody raw_body(const HttpRequest& request) {
  const std::string type = media_type(request);
  if (type == "text/plain" || type == "application/octet-stream") return RawBody::kBvh;
  if (type == "model/gltf-binary" || type == "model/gltf+json") return RawBody::kGltf;
  return RawBody::kNone;
}

// The answer to a raw body: the result's file alone, in the form it came (contacts need the
// JSON form); what the clip was read as goes in headers.
void send_file(HttpResponse& response, const StylizedMotion& motion, const MotionReply& reply) {
  response.status = 200;
  response.set_header("X-Motion-Frames", std::to_string(motion.clip.frames));
  response.set_header("X-Motion-Rig", reply.import.rig);
  response.set_header("X-Motion-Up-Axis", std::string(up_axis_name(reply.import.up_axis)));
  const char* type = reply.form != MotionForm::kGltf ? "text/plain; charset=utf-8"
                     : source_is_binary(*reply.gltf) ? "model/gltf-binary"
                                                     : "model/gltf+json";
  response.set_content(answer_file(motion.clip, reply), type);
}

ClientGone client_gone(const HttpRequest& request) {
  return [peer = request.peer_closed] { return peer && peer->load(); };
}

}  // namespace

Service::Service(std::shared_ptr<const Stylizer> stylizer, const BatcherOptions& batcher, const ServiceOptions& options)
    : stylizer_(std::move(stylizer)),
      options_(options),
      metrics_({{"styles", std::to_string(stylizer_->style_labels().size())},
                {"window", std::to_string(stylizer_->window())},
                {"transfer_net_steps", [&] {
                   for (const auto& m : stylizer_->models())
                     if (m.tag == "transfer_net") return std::to_string(m.steps);
                   return std::string("0");
                 }()}}),
      batcher_(stylizer_, batcher, [this](int windows, int requests, double seconds) {
        metrics_.record_batch(windows, requests);
        metrics_.record_compute(seconds);
      }) {
  metrics_.set_queue_depth([this] { return batcher_.queue_depth(); });
  export_process_memory();
  add_routes();
}

HttpServerOptions Service::http_options() const {
  HttpServerOptions o;
  o.limits.max_body_bytes = options_.max_body_bytes;
  o.max_inflight_bytes = options_.max_inflight_bytes;
  o.header_timeout_ms = options_.header_timeout_ms;
  o.body_timeout_ms = options_.body_timeout_ms;
  o.handler_threads = options_.http_threads;
  o.max_connections = options_.max_connections;
  return o;
}

void Service::add_routes() {
  const std::vector<std::string> json_body = {kJson};
  const std::vector<std::string> json_or_file = {kJson, "text/plain", "application/octet-stream", "model/gltf-binary",
                                                 "model/gltf+json"};
  const auto get = [&](const char* path, const char* endpoint, bool key, RouteHandler run) {
    routes_.push_back({"GET", path, endpoint, key, {}, std::move(run)});
  };
  const auto post = [&](const char* path, const char* endpoint, const std::vector<std::string>& types, RouteHandler run) {
    routes_.push_back({"POST", path, endpoint, true, types, std::move(run)});
  };
  get("/healthz", "healthz", false, [](const auto&, auto& res) { send_json(res, 200, {{"status", "ok"}}); });
  get("/readyz", "readyz", false, [this](const auto&, auto& res) {
    if (!ready_) throw ApiError(ErrorKind::kNotReady, "the models are still loading or the server is draining");
    send_json(res, 200, {{"status", "ready"}});
  });
  get("/metrics", "metrics_text", false, [this](const auto&, auto& res) {
    res.set_content(metrics_.render(), "text/plain; version=0.0.4");
  });
  get("/version", "version", false, [this](const auto&, auto& res) { version(res); });
  get("/openapi.yaml", "openapi", false, [](const auto&, auto& res) { res.set_content(openapi_text(), "application/yaml"); });
  get("/styles", "styles", true, [this](const auto&, auto& res) { styles(res); });
  get("/models", "models", true, [this](const auto&, auto& res) { models(res); });
  post("/transfer", "transfer", json_or_file, [this](const auto& req, auto& res) { transfer(req, res); });
  post("/interpolate", "interpolate", json_body, [this](const auto& req, auto& res) { interpolate(req, res); });
  post("/edit-contacts", "edit-contacts", json_body, [this](const auto& req, auto& res) { edit_contacts(req, res); });
  post("/project", "project", json_or_file, [this](const auto& req, auto& res) { project(req, res); });
  post("/metrics", "metrics", json_body, [this](const auto& req, auto& res) { measure(req, res); });
}

const Service::Route* Service::find_route(const std::string& method, const std::string& path,
                                          std::string* out_allowed) const {
  // HEAD is GET without the body (the connection layer leaves it out).
  const Route* found = nullptr;
  for (const Route& r : routes_) {
    if (r.path != path) continue;
    if (r.method == method || (method == "HEAD" && r.method == "GET")) found = &r;
    *out_allowed += (out_allowed->empty() ? "" : ", ") + r.method + (r.method == "GET" ? ", HEAD" : "");
  }
  return found;
}

void Service::check_body_type(const Route& route, const HttpRequest& request) const {
  if (route.method != "POST") return;
  const std::string type = media_type(request);
  // A body without a Content-Type is read as JSON, the API's own form.
  if (type.empty() || std::find(route.body_types.begin(), route.body_types.end(), type) != route.body_types.end()) return;
  std::string accepted;
  for (const std::string& t : route.body_types) accepted += (accepted.empty() ? "" : ", ") + t;
  throw ApiError(ErrorKind::kUnsupportedMedia,
                 "Content-Type '" + quoted_prefix(type) + "' is not accepted here; send " + accepted +
                     (route.body_types.size() > 1
                          ? " (text/plain: the BVH file itself, model/gltf-binary: the GLB, options in the query)"
                          : ""),
                 "Content-Type");
}

bool Service::authorised(const HttpRequest& request) const {
  if (options_.api_keys.empty()) return true;
  std::string key = request.get_header_value("X-API-Key");
  const std::string bearer = request.get_header_value("Authorization");
  if (key.empty() && bearer.rfind("Bearer ", 0) == 0) key = bearer.substr(7);
  bool match = false;
  for (const std::string& k : options_.api_keys) match |= constant_time_equal(key, k);
  return match && !key.empty();
}

Clock::time_point Service::deadline_of(const HttpRequest& request) const {
  const int ms = request_timeout_ms(request.get_header_value("X-Request-Timeout-Ms"), options_.request_timeout_ms);
  return Clock::now() + std::chrono::milliseconds(ms);
}

void Service::record(const std::string& endpoint, const std::string& id, const HttpRequest& request, int status,
                     Clock::time_point start, const std::string& message) {
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  metrics_.record_request(endpoint, status, seconds);
  spdlog::info("\"request_id\":{},\"endpoint\":{},\"method\":{},\"status\":{},\"seconds\":{:.4f},\"bytes_in\":{}{}",
               dump(id), dump(endpoint), dump(quoted_prefix(request.method, 16)), status, seconds,
               request.body.size(), message.empty() ? "" : ",\"message\":" + dump(message));
}

void Service::handle(const HttpRequest& request, HttpResponse& response) {
  const Clock::time_point start = Clock::now();
  const std::string client_id = request.get_header_value("X-Request-Id");
  const bool id_ok = client_id.empty() || usable_request_id(client_id);
  const std::string id = id_ok && !client_id.empty() ? client_id : new_request_id();
  std::string allowed;
  const Route* route = find_route(request.method, request.path, &allowed);
  std::string endpoint = route ? route->endpoint : allowed.empty() ? "not_found"
                         : request.method == "OPTIONS"              ? "options"
                                                                    : "method_not_allowed";
  try {
    if (!options_.cors.allows(request)) {
      throw ApiError(ErrorKind::kForbiddenOrigin, "requests from origin '" + quoted_prefix(request.get_header_value("Origin")) +
                                                      "' are not allowed (the server's --cors-origins)");
    }
    if (!route && allowed.empty()) {
      if (serve_site_file(request, response)) {
        endpoint = "page";
      } else if (request.path == "/" && (request.method == "GET" || request.method == "HEAD")) {
        throw ApiError(ErrorKind::kNotFound, "the page is not built here (scripts/setup.sh builds web/dist); the API is served");
      } else {
        throw ApiError(ErrorKind::kNotFound, "no such route");
      }
    }
    if (!route && request.method == "OPTIONS") {
      // A CORS preflight, or a client asking what the route takes.
      if (is_preflight(request)) {
        options_.cors.answer_preflight(request, allowed, response);
      } else {
        response.status = 204;
        response.set_header("Allow", allowed + ", OPTIONS");
      }
    } else if (!route && endpoint != "page") {
      response.set_header("Allow", allowed + ", OPTIONS");
      throw ApiError(ErrorKind::kMethodNotAllowed, request.path + " takes " + allowed);
    }
    if (!id_ok) {
      throw ApiError(ErrorKind::kInvalidHeader, "X-Request-Id must be 1 to 128 visible ASCII characters", "X-Request-Id");
    }
    if (route) {
      if (route->needs_key && !authorised(request)) throw ApiError(ErrorKind::kUnauthorised, "a valid API key is required");
      check_body_type(*route, request);
      route->run(request, response);
    }
  } catch (const ApiError& e) {
    response.body.clear();
    send_error(response, e);
  } catch (const std::exception& e) {
    // A library's exception text is for our log, not for the client.
    spdlog::error("\"request_id\":{},\"message\":{}", dump(id), dump(std::string("internal error: ") + e.what()));
    response.body.clear();
    send_error(response, ApiError(ErrorKind::kInternal, "internal error (request id " + id + ")"));
  }
  response.set_header("X-Request-Id", id);
  options_.cors.add_response_headers(request, response);
  record(endpoint, id, request, response.status, start);
}

HttpResponse Service::refuse(const HttpRequest& request, const HttpParseError& error) {
  const Clock::time_point start = Clock::now();
  const std::string client_id = request.get_header_value("X-Request-Id");
  const std::string id = usable_request_id(client_id) ? client_id : new_request_id();
  std::string allowed;
  const Route* route = request.path.empty() ? nullptr : find_route(request.method, request.path, &allowed);
  HttpResponse response;
  send_error(response, ApiError(error.kind, error.message));
  response.set_header("X-Request-Id", id);
  options_.cors.add_response_headers(request, response);
  record(route ? route->endpoint : "http", id, request, response.status, start, error.message);
  return response;
}

void Service::export_process_memory() {
  metrics_.add_sample("motionstyle_process_resident_bytes", "gauge", "Resident memory of the server process.",
                      [] { return read_process_memory().resident_bytes; });
  metrics_.add_sample("motionstyle_heap_in_use_bytes", "gauge",
                      "Bytes malloc has handed out and not had back (models, buffers, requests).",
                      [] { return read_process_memory().heap_in_use_bytes; });
  metrics_.add_sample("motionstyle_heap_mapped_bytes", "gauge",
                      "Of those, the large blocks malloc maps on their own.",
                      [] { return read_process_memory().heap_mapped_bytes; });
  metrics_.add_sample("motionstyle_heap_free_bytes", "gauge",
                      "Bytes freed but kept in malloc's arenas for reuse (resident until trimmed).",
                      [] { return read_process_memory().heap_free_bytes; });
}

void Service::export_http_stats(std::shared_ptr<const HttpServerStats> stats) {
  metrics_.add_sample("motionstyle_http_inflight_budget_bytes", "gauge",
                      "Bytes of requests the connection layer may hold at once (--max-inflight-mb).",
                      [stats] { return static_cast<double>(stats->inflight_budget_bytes); });
  metrics_.add_sample("motionstyle_http_inflight_bytes", "gauge",
                      "Bytes of requests held now: declared or arrived bodies until answered, and read buffers.",
                      [stats] { return static_cast<double>(stats->inflight_bytes.load()); });
  metrics_.add_sample("motionstyle_http_inflight_refusals_total", "counter",
                      "Requests answered 503 because their body would pass --max-inflight-mb.",
                      [stats] { return static_cast<double>(stats->inflight_refusals.load()); });
}

template <typename T>
JobOutcome<T> Service::await(std::optional<std::future<JobOutcome<T>>> future, Clock::time_point deadline) {
  if (!future) throw ApiError(ErrorKind::kOverloaded, "the server is at capacity; retry later");
  if (future->wait_until(deadline) != std::future_status::ready) {
    throw ApiError(ErrorKind::kDeadlineExceeded, "the request's deadline passed before it finished");
  }
  JobOutcome<T> outcome = future->get();
  if (outcome.fate == JobFate::kExpired) {
    throw ApiError(ErrorKind::kDeadlineExceeded, "the request's deadline passed in the queue");
  }
  // Nobody reads this answer; the status (nginx's 499) is for the log and the metrics.
  if (outcome.fate == JobFate::kAbandoned) {
    throw ApiError(ErrorKind::kClientClosed, "the client closed the connection before its request ran");
  }
  metrics_.record_queue(outcome.queue_seconds);
  if (!outcome.result.ok()) throw engine_error(outcome.result.status());
  return outcome;
}

template <typename T>
T Service::run_task(std::function<Result<T>()> compute, Clock::time_point deadline, const HttpRequest& request) {
  auto result = std::make_shared<Result<T>>(Status::Error(ErrorCode::kInternal, "", "not run"));
  auto job = [result, compute = std::move(compute)] { *result = compute(); };
  await(batcher_.submit(std::move(job), deadline, client_gone(request)), deadline);
  // The job has run: the future was ready, so its writes are visible here.
  if (!result->ok()) throw engine_error(result->status());
  return std::move(*result).value();
}

void Service::transfer(const HttpRequest& http, HttpResponse& response) {
  const Clock::time_point deadline = deadline_of(http);
  const RawBody raw = raw_body(http);
  auto parsed = parse_transfer(raw != RawBody::kNone ? transfer_body_from_query(http.params, http.body, raw == RawBody::kGltf)
                                                : parse_body(http.body));
  const auto outcome = await(batcher_.submit(std::move(parsed.request), deadline, client_gone(http)), deadline);
  if (raw != RawBody::kNone) return send_file(response, outcome.result.value(), parsed.reply);
  send_json(response, 200, stylized_json(outcome.result.value(), parsed.reply));
}

void Service::project(const HttpRequest& http, HttpResponse& response) {
  const Clock::time_point deadline = deadline_of(http);
  const RawBody raw = raw_body(http);
  auto parsed = parse_project(raw != RawBody::kNone ? project_body_from_query(http.params, http.body, raw == RawBody::kGltf)
                                                : parse_body(http.body));
  const auto outcome = await(batcher_.submit(std::move(parsed.request), deadline, client_gone(http)), deadline);
  if (raw != RawBody::kNone) return send_file(response, outcome.result.value(), parsed.reply);
  send_json(response, 200, stylized_json(outcome.result.value(), parsed.reply));
}

void Service::interpolate(const HttpRequest& http, HttpResponse& response) {
  const Clock::time_point deadline = deadline_of(http);
  auto parsed = parse_interpolate(parse_body(http.body));
  const std::vector<StyleFactors> steps = parsed.request.steps;
  const std::vector<StylizedMotion> results = run_task<std::vector<StylizedMotion>>(
      [stylizer = stylizer_, request = std::move(parsed.request)] { return stylizer->interpolate(request); }, deadline,
      http);
  json out = json::array();
  for (size_t i = 0; i < results.size(); ++i) {
    json r = stylized_json(results[i], parsed.reply);
    const StyleFactors& f = steps[i];
    r["factors"] = {{"style", f.style}, {"contact", f.contact}, {"trajectory", f.trajectory}};
    out.push_back(std::move(r));
  }
  send_json(response, 200, {{"results", out}});
}

void Service::edit_contacts(const HttpRequest& http, HttpResponse& response) {
  const Clock::time_point deadline = deadline_of(http);
  auto parsed = parse_edit_contacts(parse_body(http.body));
  const ContactEditResult r = run_task<ContactEditResult>(
      [stylizer = stylizer_, request = std::move(parsed.request)] { return stylizer->edit_contacts(request); }, deadline,
      http);
  json out = stylized_json(r.motion, parsed.reply);
  out["requested_contacts"] = contacts_json(r.requested);
  out["agreement_before"] = r.agreement_before;
  out["agreement_after"] = r.agreement_after;
  out["contact_precision"] = r.changes.precision();
  out["contact_recall"] = r.changes.recall();
  send_json(response, 200, out);
}

void Service::measure(const HttpRequest& http, HttpResponse& response) {
  const Clock::time_point deadline = deadline_of(http);
  MetricsRequest request = parse_metrics(parse_body(http.body), stylizer_->style_labels());
  const json report = run_task<json>(
      [stylizer = stylizer_, request = std::move(request)] {
        return quality_report(*stylizer, request.motion, request.reference, request.style);
      },
      deadline, http);
  send_json(response, 200, report);
}

void Service::styles(HttpResponse& response) const {
  json list = json::array();
  for (const std::string& name : stylizer_->style_names()) {
    list.push_back({{"name", name}, {"seconds", stylizer_->style_seconds(name)}, {"learnt", stylizer_->style_learnt(name)}});
  }
  send_json(response, 200, {{"styles", list}});
}

void Service::models(HttpResponse& response) const {
  json list = json::array();
  for (const ModelDescription& m : stylizer_->models()) {
    list.push_back({{"tag", m.tag}, {"steps", m.steps}, {"data_hash", m.data_hash},
                    {"hyper_parameters", json::parse(m.hyper_parameters, nullptr, false)},
                    {"training", json::parse(m.training, nullptr, false)}});
  }
  send_json(response, 200, {{"models", list}, {"style_labels", stylizer_->style_labels()},
                            {"window_frames", stylizer_->window()}, {"fps", std::lround(1.0 / kModelFrameTime)},
                            {"max_batch", batcher_.options().max_batch}, {"workers", batcher_.options().workers}});
}

void Service::version(HttpResponse& response) const {
  json models = json::array();
  for (const ModelDescription& m : stylizer_->models()) {
    models.push_back({{"tag", m.tag}, {"steps", m.steps}, {"data_hash", m.data_hash}});
  }
  send_json(response, 200, {{"version", build_version()}, {"git_revision", build_revision()}, {"models", models}});
}

bool Service::serve_site_file(const HttpRequest& request, HttpResponse& response) const {
  if (!options_.site || (request.method != "GET" && request.method != "HEAD")) return false;
  const StaticSite::File* file = options_.site->find(request.path);
  if (!file) return false;
  response.status = 200;
  response.set_content(file->content, file->content_type);
  // Revalidated on each load, so that a rebuilt page shows at once.
  response.set_header("Cache-Control", "no-cache");
  return true;
}

Status Service::warm_up(const Clip& clip) {
  // The first pass through each network allocates and picks kernels: pay it before serving.
  TransferRequest request{{clip, {}}, {std::nullopt, stylizer_->style_names().front()}, std::nullopt, std::nullopt, {}, 1.0};
  auto future = batcher_.submit(std::move(request), Clock::now() + std::chrono::minutes(5));
  if (!future) return Status::Error("warm-up: the queue refused the job");
  JobOutcome<StylizedMotion> outcome = future->get();
  if (!outcome.result.ok()) return Status::Error("warm-up: " + outcome.result.message());
  ready_ = true;
  return Status::Ok();
}

std::unique_ptr<HttpServer> make_http_server(Service& service) {
  auto server = std::make_unique<HttpServer>(
      service.http_options(), [&service](const HttpRequest& req, HttpResponse& res) { service.handle(req, res); },
      [&service](const HttpRequest& req, const HttpParseError& error) { return service.refuse(req, error); });
  service.export_http_stats(server->stats());
  return server;
}

}  // namespace motionstyle::server
