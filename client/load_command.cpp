// `motionstyle load`: the arguments, the request body of each endpoint, and the report table.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "client/arguments.h"
#include "client/load_generator.h"
#include "client/request_bodies.h"
#include "client/server_pool.h"
#include "core/motion/text_file.h"

namespace motionstyle {
namespace {

using nlohmann::json;

const char* kLoadUsage =
    "usage: motionstyle load [--server URL[,URL...]] [--endpoint transfer] (--concurrency 1,4,16 | --rate R[,R...])\n"
    "         [--duration S] [--requests N] [--arrival constant|poisson] [--max-in-flight N] [--csv FILE]\n"
    "         [--content A.bvh] [--style-name NAME] [--body FILE.json] [--api-key KEY] [--timeout S] [--seed N]\n"
    "  Closed loop (--concurrency): N clients, each sending its next request when the last is answered.\n"
    "  Open loop (--rate): requests at R per second whatever the server does; latency counts from each\n"
    "  request's intended send time. Each step stops after --requests (default 200 closed, unbounded\n"
    "  open) or --duration seconds (default 10). Endpoints: transfer, project, metrics, edit-contacts,\n"
    "  interpolate (bodies built from --content and --style-name, or --body FILE), or healthz, readyz,\n"
    "  styles, models (GET). The server's queue and compute time come from its GET /metrics.\n";

Result<std::vector<double>> number_list(const std::string& text, const std::string& flag) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || *end != '\0' || v <= 0) return Status::Error(flag + ": '" + item + "' is not a positive number");
    values.push_back(v);
  }
  if (values.empty()) return Status::Error(flag + " needs at least one value");
  return values;
}

// The request every step sends: the method, path and body for `endpoint`.
Status describe_request(const std::string& endpoint, Arguments& a, LoadTarget* target) {
  for (const char* get : {"healthz", "readyz", "styles", "models"}) {
    if (endpoint == get) {
      target->method = "GET";
      target->path = "/" + endpoint;
      return Status::Ok();
    }
  }
  target->path = "/" + endpoint;
  if (a.has("--body")) {
    auto body = read_text_file(a.get("--body"));
    if (!body.ok()) return body.status();
    target->body = body.value();
    return Status::Ok();
  }
  auto clip = motion_body(a.get("--content", "data/samples/dataset-2_walk_normal_001.bvh"), nullptr);
  if (!clip.ok()) return clip.status();
  const json style = {{"name", a.get("--style-name", "elderly")}};
  json body;
  if (endpoint == "transfer") body = {{"content", clip.value()}, {"style", style}};
  else if (endpoint == "project" || endpoint == "metrics") body = {{"motion", clip.value()}};
  else if (endpoint == "edit-contacts") body = {{"motion", clip.value()}, {"swap_legs", true}, {"iterations", 50}};
  else if (endpoint == "interpolate") body = {{"content", clip.value()}, {"target", style},
                                              {"steps", {{{"style", 0.0}}, {{"style", 0.5}}, {{"style", 1.0}}}}};
  else return Status::Error("--endpoint '" + endpoint + "' is not one load can drive");
  target->body = body.dump();
  return Status::Ok();
}

std::string errors_text(const StepReport& r) {
  std::string text;
  for (const auto& [status, n] : r.errors) text += (text.empty() ? "" : " ") + status + ":" + std::to_string(n);
  return text.empty() ? "-" : text;
}

std::string one_decimal(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", v);
  return buffer;
}

std::string ms(std::optional<double> seconds) { return seconds ? one_decimal(*seconds * 1000) : "-"; }

void print_row(const StepReport& r) {
  std::printf("%-6s %7g %9.1f %9.1f %6d %6d %-12s %7.1f %7.1f %7.1f %7.1f %7.1f %8s %8s %6s\n", r.mode.c_str(), r.level,
              r.offered_rate, r.achieved_rate, r.sent, r.ok, errors_text(r).c_str(), r.p50 * 1000, r.p90 * 1000,
              r.p95 * 1000, r.p99 * 1000, r.max * 1000, ms(r.server_queue_seconds).c_str(),
              ms(r.server_compute_seconds).c_str(),
              r.server_batch_windows ? one_decimal(*r.server_batch_windows).c_str() : "-");
  std::fflush(stdout);
}

std::string csv_row(const StepReport& r) {
  std::ostringstream out;
  out << r.mode << "," << r.level << "," << r.offered_rate << "," << r.achieved_rate << "," << r.sent << "," << r.ok << ","
      << errors_text(r) << "," << r.started_late << "," << r.p50 * 1000 << "," << r.p90 * 1000 << "," << r.p95 * 1000 << ","
      << r.p99 * 1000 << "," << r.max * 1000 << "," << r.mean * 1000 << "," << ms(r.server_queue_seconds) << ","
      << ms(r.server_compute_seconds) << "," << (r.server_batch_windows ? one_decimal(*r.server_batch_windows) : "-")
      << "\n";
  return out.str();
}

}  // namespace

int run_load(const std::vector<std::string>& args) {
  Arguments a(args, {"--server", "--endpoint", "--concurrency", "--rate", "--duration", "--requests", "--arrival",
                     "--max-in-flight", "--csv", "--content", "--style-name", "--body", "--api-key", "--timeout", "--seed"});
  if (a.has("--help")) return std::cout << kLoadUsage, 0;
  auto fail = [](const std::string& message) {
    std::cerr << "motionstyle load: " << message << "\n" << kLoadUsage;
    return 2;
  };
  LoadStep base;
  base.max_seconds = a.number("--duration", 10);
  base.max_in_flight = static_cast<int>(a.number("--max-in-flight", base.max_in_flight));
  base.seed = static_cast<unsigned>(a.number("--seed", 1));
  LoadTarget target;
  target.timeout_seconds = a.number("--timeout", target.timeout_seconds);
  if (!a.error().empty()) return fail(a.error());
  if (!a.positional().empty()) return fail("unexpected argument '" + a.positional()[0] + "'");
  if (a.has("--concurrency") == a.has("--rate")) return fail("give one of --concurrency or --rate");
  const std::string arrival = a.get("--arrival", "constant");
  if (arrival != "constant" && arrival != "poisson") return fail("--arrival must be constant or poisson");
  base.arrival = arrival == "poisson" ? Arrival::kPoisson : Arrival::kConstant;
  const bool closed = a.has("--concurrency");
  base.max_requests = static_cast<int>(a.number("--requests", closed ? 200 : 1e9));
  if (!a.error().empty()) return fail(a.error());
  if (base.max_seconds <= 0 || base.max_requests < 1) return fail("--duration and --requests must be positive");
  auto levels = number_list(a.get(closed ? "--concurrency" : "--rate"), closed ? "--concurrency" : "--rate");
  if (!levels.ok()) return fail(levels.message());
  auto where = server_target(a, "http://127.0.0.1:8080");
  if (!where.ok()) return fail(where.message());
  target.servers = where.value().servers;
  target.api_key = where.value().api_key;
  if (Status s = describe_request(a.get("--endpoint", "transfer"), a, &target); !s.ok()) return fail(s.message());

  std::string csv = "mode,level,offered_per_s,achieved_per_s,sent,ok,errors,started_late,p50_ms,p90_ms,p95_ms,p99_ms,"
                    "max_ms,mean_ms,server_queue_ms,server_compute_ms,server_batch_windows\n";
  std::printf("%-6s %7s %9s %9s %6s %6s %-12s %7s %7s %7s %7s %7s %8s %8s %6s\n", "mode", "level", "offered/s",
              "achieved/s", "sent", "ok", "errors", "p50 ms", "p90", "p95", "p99", "max", "queue ms", "batch ms", "windows");
  bool all_failed = true;
  for (double level : levels.value()) {
    LoadStep step = base;
    if (closed) step.concurrency = static_cast<int>(level);
    else step.rate = level;
    const StepReport report = run_load_step(target, step);
    print_row(report);
    csv += csv_row(report);
    all_failed &= report.ok == 0;
  }
  if (a.has("--csv")) {
    if (Status s = write_file_atomically(a.get("--csv"), csv, true); !s.ok()) return fail(s.message());
  }
  return all_failed ? 1 : 0;
}

}  // namespace motionstyle
