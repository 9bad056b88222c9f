#include "server/service.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <random>

#include "core/motion/bvh.h"
#include "core/stylize/quality_report.h"
#include "server/connection_probe.h"
#include "server/json_fields.h"
#include "server/motion_codec.h"

namespace motionstyle::server {
namespace {

using nlohmann::json;

constexpr const char* kJson = "application/json";

void send_json(httplib::Response& response, int status, const json& body) {
  response.status = status;
  response.set_content(body.dump(), kJson);
}

void send_error(httplib::Response& response, const ApiError& e) {
  if (e.code == "overloaded") response.set_header("Retry-After", "1");
  json error = {{"code", e.code}, {"message", e.what()}};
  if (!e.field.empty()) error["field"] = e.field;
  send_json(response, e.status, {{"error", error}});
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

// A Motion, or {"name": "..."} for a bundled style clip.
StyleSource read_style(const json& value, const std::string& field) {
  if (value.is_object() && value.contains("name")) {
    require_fields(value, field, {"name"});
    if (!value.at("name").is_string()) throw bad_field(join(field, "name"), "'" + join(field, "name") + "' must be a string");
    return {std::nullopt, value.at("name").get<std::string>()};
  }
  return {read_motion(value, field), ""};
}

StyleFactors read_factors(const json& body, const std::string& field, StyleFactors fallback) {
  if (!body.contains("factors") && field == "factors") return fallback;
  const json& f = field == "factors" ? body.at("factors") : body;
  require_fields(f, field, {"style", "contact", "trajectory"});
  return {number_field(f, field, "style", fallback.style, 0, 1), number_field(f, field, "contact", fallback.contact, 0, 1),
          number_field(f, field, "trajectory", fallback.trajectory, 0, 1)};
}

const json& required(const json& body, const char* key) {
  if (!body.contains(key)) throw bad_field(key, std::string("'") + key + "' is required");
  return body.at(key);
}

// The engine's refusals are about the motion (422); the message names the field when it can.
ApiError engine_error(const std::string& message) {
  const size_t colon = message.find(':');
  std::string field;
  for (const char* f : {"content", "style", "trajectory", "hip_from", "motion", "target", "reference"}) {
    if (message.compare(0, colon, f) == 0) field = f;
  }
  if (message.rfind("factors", 0) == 0 || message.rfind("speed_scale", 0) == 0) {
    return bad_field(message.substr(0, message.find(' ')), message);
  }
  if (message.rfind("unknown style name", 0) == 0) return ApiError(422, "unknown_style", message, "style.name");
  return ApiError(422, "unusable_motion", message, field);
}

// A body of BVH text (Content-Type text/plain or application/octet-stream) with the options in
// the query string: `curl --data-binary @walk.bvh 'HOST/transfer?style=elderly'`. It skips the
// JSON string round trip of the clip, the largest cost outside the networks (bench/RESULTS.md).
bool bvh_body(const httplib::Request& request) {
  const std::string type = request.get_header_value("Content-Type");
  return type.rfind("text/plain", 0) == 0 || type.rfind("application/octet-stream", 0) == 0;
}

// The query parameters as the JSON fields they stand for: `numbers` must parse as numbers,
// `strings` stay text, any other name is refused (400), like an unknown field of a JSON body.
json query_fields(const httplib::Request& request, std::initializer_list<const char*> numbers,
                  std::initializer_list<const char*> strings) {
  json out = json::object();
  const auto listed = [](std::initializer_list<const char*> names, const std::string& key) {
    return std::any_of(names.begin(), names.end(), [&](const char* n) { return key == n; });
  };
  for (const auto& [key, value] : request.params) {
    if (listed(strings, key)) {
      out[key] = value;
    } else if (listed(numbers, key)) {
      char* end = nullptr;
      const double v = std::strtod(value.c_str(), &end);
      if (value.empty() || *end != '\0') throw bad_field(key, "query parameter '" + key + "' must be a number");
      out[key] = v;
    } else {
      throw bad_field(key, "unknown query parameter '" + key + "'");
    }
  }
  return out;
}

// POST /transfer with a BVH body: the content clip, a named style, factors and speed as parameters.
json transfer_body_from_query(const httplib::Request& request) {
  const json q = query_fields(request, {"style_weight", "contact_weight", "trajectory_weight", "speed_scale"}, {"style"});
  if (!q.contains("style")) throw bad_field("style", "query parameter 'style' (a style name, GET /styles) is required");
  json body = {{"content", {{"bvh", request.body}}}, {"style", {{"name", q["style"]}}}, {"factors", json::object()}};
  for (const char* factor : {"style", "contact", "trajectory"}) {
    const std::string key = std::string(factor) + "_weight";
    if (q.contains(key)) body["factors"][factor] = q[key];
  }
  if (q.contains("speed_scale")) body["speed_scale"] = q["speed_scale"];
  return body;
}

// The answer to a BVH body: the result's BVH text alone (contacts need the JSON form).
void send_bvh(httplib::Response& response, const StylizedMotion& motion) {
  response.status = 200;
  response.set_header("X-Motion-Frames", std::to_string(motion.clip.frames));
  response.set_content(format_bvh(motion.clip), "text/plain; charset=utf-8");
}

ClientGone client_gone(const httplib::Request& request) {
  return client_gone_probe(request.local_port, request.remote_addr, request.remote_port);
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
}

bool Service::authorised(const httplib::Request& request) const {
  if (options_.api_keys.empty()) return true;
  std::string key = request.get_header_value("X-API-Key");
  const std::string bearer = request.get_header_value("Authorization");
  if (key.empty() && bearer.rfind("Bearer ", 0) == 0) key = bearer.substr(7);
  bool match = false;
  for (const std::string& k : options_.api_keys) match |= constant_time_equal(key, k);
  return match && !key.empty();
}

Clock::time_point Service::deadline_of(const httplib::Request& request) const {
  int ms = options_.request_timeout_ms;
  const std::string header = request.get_header_value("X-Request-Timeout-Ms");
  if (!header.empty()) {
    char* end = nullptr;
    const long v = std::strtol(header.c_str(), &end, 10);
    if (end == header.c_str() || *end != '\0' || v <= 0) {
      throw ApiError(400, "invalid_header", "X-Request-Timeout-Ms must be a positive integer", "X-Request-Timeout-Ms");
    }
    ms = static_cast<int>(std::min<long>(v, ms));
  }
  return Clock::now() + std::chrono::milliseconds(ms);
}

Service::Handler Service::wrap(const std::string& endpoint, bool needs_key, Handler handler) {
  return [this, endpoint, needs_key, handler](const httplib::Request& request, httplib::Response& response) {
    const Clock::time_point start = Clock::now();
    std::string id = request.get_header_value("X-Request-Id");
    if (id.empty() || id.size() > 128) id = new_request_id();
    response.set_header("X-Request-Id", id);
    try {
      if (needs_key && !authorised(request)) throw ApiError(401, "unauthorised", "a valid API key is required");
      handler(request, response);
    } catch (const ApiError& e) {
      send_error(response, e);
    } catch (const std::exception& e) {
      send_error(response, ApiError(500, "internal", std::string("internal error: ") + e.what()));
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    metrics_.record_request(endpoint, response.status, seconds);
    spdlog::info("\"request_id\":{},\"endpoint\":{},\"status\":{},\"seconds\":{:.4f},\"bytes_in\":{}",
                 json(id).dump(), json(endpoint).dump(), response.status, seconds, request.body.size());
  };
}

template <typename T>
JobOutcome<T> Service::await(std::optional<std::future<JobOutcome<T>>> future, Clock::time_point deadline) {
  if (!future) throw ApiError(503, "overloaded", "the server is at capacity; retry later");
  if (future->wait_until(deadline) != std::future_status::ready) {
    throw ApiError(504, "deadline_exceeded", "the request's deadline passed before it finished");
  }
  JobOutcome<T> outcome = future->get();
  if (outcome.fate == JobFate::kExpired) throw ApiError(504, "deadline_exceeded", "the request's deadline passed in the queue");
  // Nobody reads this answer; the status (nginx's 499) is for the log and the metrics.
  if (outcome.fate == JobFate::kAbandoned) {
    throw ApiError(499, "client_closed_request", "the client closed the connection before its request ran");
  }
  metrics_.record_queue(outcome.queue_seconds);
  if (!outcome.result.ok()) throw engine_error(outcome.result.message());
  return outcome;
}

void Service::transfer(const httplib::Request& http, httplib::Response& response) {
  const Clock::time_point deadline = deadline_of(http);
  const bool raw = bvh_body(http);
  const json body = raw ? transfer_body_from_query(http) : parse_body(http.body);
  require_fields(body, "", {"content", "style", "trajectory", "hip_from", "factors", "speed_scale"});
  TransferRequest request;
  MotionForm form;
  request.content = read_motion(required(body, "content"), "content", &form);
  request.style = read_style(required(body, "style"), "style");
  if (body.contains("trajectory")) request.trajectory = read_motion(body.at("trajectory"), "trajectory");
  if (body.contains("hip_from")) request.hip_from = read_motion(body.at("hip_from"), "hip_from");
  request.factors = read_factors(body, "factors", {});
  request.speed_scale = number_field(body, "", "speed_scale", 1.0, 0.05, 4.0);
  const auto outcome = await(batcher_.submit(std::move(request), deadline, client_gone(http)), deadline);
  if (raw) return send_bvh(response, outcome.result.value());
  send_json(response, 200, stylized_json(outcome.result.value(), form));
}

void Service::project(const httplib::Request& http, httplib::Response& response) {
  const Clock::time_point deadline = deadline_of(http);
  const bool raw = bvh_body(http);
  json body = raw ? query_fields(http, {"speed_scale"}, {}) : parse_body(http.body);
  if (raw) body["motion"] = {{"bvh", http.body}};
  require_fields(body, "", {"motion", "speed_scale", "hip_from"});
  ProjectRequest request;
  MotionForm form;
  request.motion = read_motion(required(body, "motion"), "motion", &form);
  if (body.contains("hip_from")) request.hip_from = read_motion(body.at("hip_from"), "hip_from");
  request.speed_scale = number_field(body, "", "speed_scale", 1.0, 0.05, 4.0);
  const auto outcome = await(batcher_.submit(std::move(request), deadline, client_gone(http)), deadline);
  if (raw) return send_bvh(response, outcome.result.value());
  send_json(response, 200, stylized_json(outcome.result.value(), form));
}

void Service::interpolate(const httplib::Request& http, httplib::Response& response) {
  const Clock::time_point deadline = deadline_of(http);
  const json body = parse_body(http.body);
  require_fields(body, "", {"content", "target", "steps", "speed_scale"});
  InterpolateRequest request;
  MotionForm form;
  request.content = read_motion(required(body, "content"), "content", &form);
  request.target = read_style(required(body, "target"), "target");
  const json& steps = required(body, "steps");
  if (!steps.is_array() || steps.empty() || steps.size() > 64) {
    throw bad_field("steps", "'steps' must be a list of 1 to 64 factor sets");
  }
  for (size_t i = 0; i < steps.size(); ++i) {
    request.steps.push_back(read_factors(steps[i], "steps[" + std::to_string(i) + "]", {}));
  }
  request.speed_scale = number_field(body, "", "speed_scale", 1.0, 0.05, 4.0);
  Result<std::vector<StylizedMotion>> result = Status::Error("not run");
  await(batcher_.submit([&] { result = stylizer_->interpolate(request); }, deadline, client_gone(http)), deadline);
  if (!result.ok()) throw engine_error(result.message());
  json results = json::array();
  for (size_t i = 0; i < result.value().size(); ++i) {
    json r = stylized_json(result.value()[i], form);
    const StyleFactors& f = request.steps[i];
    r["factors"] = {{"style", f.style}, {"contact", f.contact}, {"trajectory", f.trajectory}};
    results.push_back(std::move(r));
  }
  send_json(response, 200, {{"results", results}});
}

void Service::edit_contacts(const httplib::Request& http, httplib::Response& response) {
  const Clock::time_point deadline = deadline_of(http);
  const json body = parse_body(http.body);
  require_fields(body, "", {"motion", "contacts", "footsteps", "swap_legs", "lambda", "sigma", "iterations"});
  ContactEditRequest request;
  MotionForm form;
  request.motion = read_motion(required(body, "motion"), "motion", &form);
  if (body.contains("contacts") + body.contains("footsteps") + body.contains("swap_legs") != 1) {
    throw bad_field("contacts", "give exactly one of 'contacts', 'footsteps' and 'swap_legs'");
  }
  request.swap_legs = body.contains("swap_legs");
  if (request.swap_legs && body.at("swap_legs") != true) throw bad_field("swap_legs", "'swap_legs' can only be true");
  if (body.contains("contacts")) {
    const json& c = body.at("contacts");
    if (!c.is_array()) throw bad_field("contacts", "'contacts' must be a list of [left, right] pairs of 0 or 1");
    ContactLabels labels;
    for (const json& pair : c) {
      if (!pair.is_array() || pair.size() != 2 || !pair[0].is_number_integer() || !pair[1].is_number_integer() ||
          pair[0].get<int>() < 0 || pair[0].get<int>() > 1 || pair[1].get<int>() < 0 || pair[1].get<int>() > 1) {
        throw bad_field("contacts", "'contacts' must be a list of [left, right] pairs of 0 or 1");
      }
      labels.push_back({static_cast<uint8_t>(pair[0].get<int>()), static_cast<uint8_t>(pair[1].get<int>())});
    }
    request.contacts = labels;
  } else if (!request.swap_legs) {
    const json& steps = body.at("footsteps");
    if (!steps.is_array() || steps.empty()) throw bad_field("footsteps", "'footsteps' must be a non-empty list");
    for (size_t i = 0; i < steps.size(); ++i) {
      const std::string field = "footsteps[" + std::to_string(i) + "]";
      require_fields(steps[i], field, {"foot", "start", "end"});
      const json& foot = required(steps[i], "foot");
      if (!foot.is_string() || (foot != "left" && foot != "right")) {
        throw bad_field(join(field, "foot"), "'" + join(field, "foot") + "' must be \"left\" or \"right\"");
      }
      request.footsteps.push_back({foot == "left" ? 0 : 1, integer_field(steps[i], field, "start", 0, 0, 1 << 24),
                                   integer_field(steps[i], field, "end", 0, 0, 1 << 24)});
    }
  }
  request.lambda = number_field(body, "", "lambda", request.lambda, 0, 1e4);
  request.sigma = number_field(body, "", "sigma", request.sigma, 0, 1e4);
  request.iterations = integer_field(body, "", "iterations", request.iterations, 0, 2000);
  Result<ContactEditResult> result = Status::Error("not run");
  await(batcher_.submit([&] { result = stylizer_->edit_contacts(request); }, deadline, client_gone(http)), deadline);
  if (!result.ok()) {
    const std::string& m = result.message();
    if (m.rfind("footsteps", 0) == 0 || m.rfind("contacts", 0) == 0) throw bad_field(m.substr(0, m.find(':')), m);
    throw engine_error(m);
  }
  const ContactEditResult& r = result.value();
  json out = stylized_json(r.motion, form);
  out["requested_contacts"] = contacts_json(r.requested);
  out["agreement_before"] = r.agreement_before;
  out["agreement_after"] = r.agreement_after;
  out["contact_precision"] = r.changes.precision();
  out["contact_recall"] = r.changes.recall();
  send_json(response, 200, out);
}

void Service::measure(const httplib::Request& http, httplib::Response& response) {
  const Clock::time_point deadline = deadline_of(http);
  const json body = parse_body(http.body);
  require_fields(body, "", {"motion", "reference", "style"});
  const MotionInput motion = read_motion(required(body, "motion"), "motion");
  std::optional<MotionInput> reference;
  if (body.contains("reference")) reference = read_motion(body.at("reference"), "reference");
  std::string style;
  if (body.contains("style")) {
    if (!body.at("style").is_string()) throw bad_field("style", "'style' must be a style label");
    style = body.at("style").get<std::string>();
    const auto& labels = stylizer_->style_labels();
    if (std::find(labels.begin(), labels.end(), style) == labels.end()) {
      throw ApiError(422, "unknown_style", "unknown style '" + style + "'", "style");
    }
  }
  Result<json> report = Status::Error("not run");
  await(batcher_.submit([&] { report = quality_report(*stylizer_, motion, reference, style); }, deadline, client_gone(http)), deadline);
  if (!report.ok()) throw engine_error(report.message());
  send_json(response, 200, report.value());
}

void Service::styles(httplib::Response& response) const {
  json list = json::array();
  for (const std::string& name : stylizer_->style_names()) {
    list.push_back({{"name", name}, {"seconds", stylizer_->style_seconds(name)}});
  }
  send_json(response, 200, {{"styles", list}});
}

void Service::models(httplib::Response& response) const {
  json list = json::array();
  for (const ModelDescription& m : stylizer_->models()) {
    list.push_back({{"tag", m.tag}, {"steps", m.steps}, {"data_hash", m.data_hash},
                    {"hyper_parameters", json::parse(m.hyper_parameters, nullptr, false)},
                    {"training", json::parse(m.training, nullptr, false)}});
  }
  send_json(response, 200, {{"models", list}, {"style_labels", stylizer_->style_labels()},
                            {"window_frames", stylizer_->window()}, {"fps", 30},
                            {"max_batch", batcher_.options().max_batch}, {"workers", batcher_.options().workers}});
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

void Service::install(httplib::Server& http) {
  const size_t threads = static_cast<size_t>(std::max(2, options_.http_threads));
  http.new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
  // An idle kept-alive connection gives its thread back after 2 s (httplib's default is 5).
  http.set_keep_alive_timeout(2);
  http.set_payload_max_length(options_.max_body_bytes);
  // Small responses must not wait for the peer's delayed ACK (Nagle).
  http.set_tcp_nodelay(true);
  http.Get("/healthz", wrap("healthz", false, [](const auto&, auto& res) { send_json(res, 200, {{"status", "ok"}}); }));
  http.Get("/readyz", wrap("readyz", false, [this](const auto&, auto& res) {
             if (!ready_) throw ApiError(503, "not_ready", "the models are still loading or the server is draining");
             send_json(res, 200, {{"status", "ready"}});
           }));
  http.Get("/metrics", wrap("metrics_text", false, [this](const auto&, auto& res) {
             res.set_content(metrics_.render(), "text/plain; version=0.0.4");
           }));
  http.Get("/styles", wrap("styles", true, [this](const auto&, auto& res) { styles(res); }));
  http.Get("/models", wrap("models", true, [this](const auto&, auto& res) { models(res); }));
  http.Post("/transfer", wrap("transfer", true, [this](const auto& req, auto& res) { transfer(req, res); }));
  http.Post("/interpolate", wrap("interpolate", true, [this](const auto& req, auto& res) { interpolate(req, res); }));
  http.Post("/edit-contacts", wrap("edit-contacts", true, [this](const auto& req, auto& res) { edit_contacts(req, res); }));
  http.Post("/project", wrap("project", true, [this](const auto& req, auto& res) { project(req, res); }));
  http.Post("/metrics", wrap("metrics", true, [this](const auto& req, auto& res) { measure(req, res); }));
  // httplib's own refusals (413 too large, 404 no such route, ...) in our error format.
  http.set_error_handler([](const httplib::Request&, httplib::Response& res) {
    if (!res.body.empty()) return;
    if (res.status == 413) {
      send_error(res, ApiError(413, "too_large", "the request body is larger than the server accepts"));
    } else if (res.status == 404) {
      send_error(res, ApiError(404, "not_found", "no such route"));
    } else {
      send_error(res, ApiError(res.status, "http_error", "HTTP status " + std::to_string(res.status)));
    }
  });
}

}  // namespace motionstyle::server
