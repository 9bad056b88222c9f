#include "client/clip_commands.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "client/arguments.h"
#include "client/motion_files.h"
#include "client/request_bodies.h"
#include "client/server_pool.h"
#include "core/motion/bvh.h"
#include "core/motion/text_file.h"
#include "core/nn/allocator.h"
#include "core/nn/threads.h"
#include "core/stylize/quality_report.h"
#include "core/stylize/stylizer.h"

namespace motionstyle {
namespace {

using nlohmann::json;

const std::vector<std::string> kCommonFlags = {"--models", "--joint-map", "--threads", "-o",       "--server",
                                               "--api-key", "--timeout",   "--retries", "--up-axis", "--units",
                                               "--rig",     "--channels", "--refine-steps"};

std::vector<std::string> with_common(std::vector<std::string> flags) {
  flags.insert(flags.end(), kCommonFlags.begin(), kCommonFlags.end());
  return flags;
}

const char* kWhereUsage =
    "  Where it runs: --server URL[,URL...] (or MOTIONSTYLE_SERVER) [--api-key KEY (or MOTIONSTYLE_API_KEY)]\n"
    "  [--timeout SECONDS] [--retries N], or --local [--models DIR] [--threads N] [--refine-steps N]\n"
    "  (default 120: the posture fitted toward a style clip of the same kind of motion; 0: off).\n"
    "  Clips: BVH, or glTF 2.0 by extension (.glb, .gltf: the first skin's animation). An output ending\n"
    "  .glb is written as GLB (a copy of the input's file when that was a .glb), else as BVH.\n"
    "  --up-axis auto|y|z (auto: read off the body), --units auto|cm|m|mm|dm|in|ft|cmu|CM_PER_UNIT\n"
    "  (auto: read off the body's size), --loop auto|yes|no (auto: a clip under 2 s whose ends meet),\n"
    "  --rig auto|bandai-namco|mixamo|cmu|unreal|rigify|blender,\n"
    "  --joint-map MAP.json for a rig of other joint names, --channels input|rotations (the output BVH's\n"
    "  layout: rotations for three.js and other readers that add OFFSET to position channels).\n";

int usage_error(const std::string& command, const std::string& message, const char* usage) {
  std::cerr << "motionstyle " << command << ": " << message << "\n" << usage << kWhereUsage;
  return 2;
}

int fail(const std::string& command, const std::string& message) {
  std::cerr << "motionstyle " << command << ": " << message << "\n";
  return 1;
}

// Where a command runs: the engine in-process, or a pool of servers.
struct Runner {
  std::string command;
  std::shared_ptr<const Stylizer> stylizer;  // --local
  std::unique_ptr<ServerPool> pool;  // otherwise
  MotionFileOptions options;
  std::string error;

  bool local() const { return stylizer != nullptr; }

  std::optional<LocalMotion> read(const std::string& path) {
    auto motion = read_local_motion(path, options);
    if (!motion.ok()) {
      error = motion.message();
      return std::nullopt;
    }
    return std::move(motion).value();
  }

  // A clip file as a Motion object of a request body.
  Result<json> body_motion(const std::string& path) const { return motion_body(path, options.joint_map); }

  // POSTs the body; the answer's JSON when the server said 200, else the error is set.
  std::optional<json> call(const std::string& path, Result<json> body) {
    if (!body.ok()) {
      error = body.message();
      return std::nullopt;
    }
    const ServerReply reply = pool->post(path, body.value().dump());
    if (reply.status != 200) {
      error = reply_error(reply);
      return std::nullopt;
    }
    json answer = json::parse(reply.body, nullptr, false);
    if (answer.is_discarded()) error = reply.server + " answered something that is not JSON";
    return answer.is_discarded() ? std::nullopt : std::optional<json>(std::move(answer));
  }
};

// Loads the engine for --local, or opens the servers of --server; nullopt after telling why.
std::optional<Runner> open_runner(const std::string& command, Arguments& a) {
  Runner r;
  r.command = command;
  // One intra-op thread by default, as the server's workers run: two were slower on two cores
  // (a 9 s walk with a style clip, fitted, 13.4 s against 5.5 s; by name 1.0 s against 0.8 s).
  const int threads = static_cast<int>(a.number("--threads", 1));
  RetryPolicy retry;
  retry.retries = static_cast<int>(a.number("--retries", retry.retries));
  const double timeout = a.number("--timeout", 600);
  if (!a.error().empty()) return fail(command, a.error()), std::nullopt;
  auto options = motion_file_options(a);
  if (!options.ok()) return fail(command, options.message()), std::nullopt;
  r.options = options.value();
  if (a.has("--local")) {
    nn::configure_allocator();
    nn::configure_threads(threads);
    StylizerOptions engine;
    engine.refinement.steps = static_cast<int>(a.number("--refine-steps", kDefaultRefineSteps));
    if (!a.error().empty()) return fail(command, a.error()), std::nullopt;
    if (engine.refinement.steps < 0 || engine.refinement.steps > 1000) {
      return fail(command, "--refine-steps must lie in [0, 1000]"), std::nullopt;
    }
    auto stylizer = Stylizer::Load(a.get("--models", "models/default"), engine);
    if (!stylizer.ok()) return fail(command, stylizer.message()), std::nullopt;
    r.stylizer = stylizer.value();
    return r;
  }
  auto target = server_target(a, "");
  if (!target.ok()) return fail(command, target.message() + ", or --local to run the engine in-process"), std::nullopt;
  r.pool = std::make_unique<ServerPool>(target.value().servers, target.value().api_key, timeout, retry);
  return r;
}

ContactLabels contacts_from_json(const json& value) {
  ContactLabels labels;
  if (!value.is_array()) return labels;
  for (const json& pair : value) {
    if (pair.is_array() && pair.size() == 2) {
      labels.push_back({static_cast<uint8_t>(pair[0].get<int>()), static_cast<uint8_t>(pair[1].get<int>())});
    }
  }
  return labels;
}

// Writes one result and says what it holds.
int write_result(const std::string& command, const std::string& path, const Result<std::string>& file,
                 const ContactLabels& contacts, int frames, double fps) {
  if (!file.ok()) return fail(command, file.message());
  if (Status s = write_file_atomically(path, file.value(), true); !s.ok()) return fail(command, s.message());
  int steps[2] = {0, 0};
  for (size_t f = 1; f < contacts.size(); ++f)
    for (int foot = 0; foot < 2; ++foot) steps[foot] += contacts[f][foot] && !contacts[f - 1][foot];
  std::cerr << "wrote " << path << ": " << frames << " frames at " << fps << " fps, " << steps[0] << " left and "
            << steps[1] << " right touch-downs\n";
  return 0;
}

// The engine's answer to `from`, in the form `path` asks for.
int write_result(const Runner& r, const std::string& path, const StylizedMotion& motion, const LocalMotion& from) {
  return write_result(r.command, path, local_answer_file(path, motion.clip, from, r.options.layout), motion.contacts,
                      motion.clip.frames, motion.clip.fps());
}

// A server's stylized result: {"motion": {"bvh"} | {"gltf"}, "contacts", "frames", "fps"}.
int write_result(const Runner& r, const std::string& path, const json& result) {
  if (!result.contains("motion")) return fail(r.command, "the server's answer has no motion");
  return write_result(r.command, path, remote_answer_file(path, result["motion"], r.options.layout),
                      contacts_from_json(result.value("contacts", json())), result.value("frames", 0),
                      result.value("fps", 0.0));
}

// The engine's form of a clip given by path, for --local; `file`, when given, keeps what it
// takes to answer in the file's form.
bool read_into(Runner& r, const std::string& path, MotionInput* out, LocalMotion* file = nullptr) {
  auto motion = r.read(path);
  if (!motion) return false;
  *out = motion->input;
  if (file) *file = std::move(*motion);
  return true;
}

// A mix's clips read for --local, its names as they are.
bool read_mix_into(Runner& r, const std::vector<StyleMixPart>& mix, StyleSource* out) {
  for (const StyleMixPart& part : mix) {
    WeightedStyle style{std::nullopt, part.name, part.weight};
    if (!part.path.empty()) {
      style.clip.emplace();
      if (!read_into(r, part.path, &*style.clip)) return false;
    }
    out->mix.push_back(std::move(style));
  }
  return true;
}

const char* kStyleMixUsage =
    "  --style-mix A:W,B:W,...: a mix of styles with weights (normalised), each a style name or a clip\n"
    "  (a file that exists, or a .bvh/.glb/.gltf path), e.g. elderly:0.6,feminine:0.4 or walk.bvh:0.5,elderly:0.5;\n"
    "  the contact timing and trajectory come from the entry of the largest weight.\n";

const char* kTransferUsage =
    "usage: motionstyle transfer --content A.bvh (--style B.bvh | --style-name NAME | --style-mix A:W,B:W) -o OUT.bvh\n"
    "         [--style-weight F] [--contact-weight F] [--trajectory-weight F] [--trajectory C.bvh]\n"
    "         [--speed-scale F] [--hip-from D.bvh]\n"
    "  Weights interpolate each factor from the content's (0) to the target's (1); defaults 1, 0, 0.\n"
    "  Named styles: 'motionstyle styles' (GET /styles) lists them.\n";

}  // namespace

int run_transfer(const std::vector<std::string>& args) {
  Arguments a(args, with_common({"--content", "--style", "--style-name", "--style-mix", "--style-weight",
                                 "--contact-weight", "--trajectory-weight", "--trajectory", "--speed-scale",
                                 "--hip-from"}),
              {"--local"});
  if (a.has("--help")) return std::cout << kTransferUsage << kStyleMixUsage << kWhereUsage, 0;
  TransferSpec spec{a.get("--content"), a.get("--style"), a.get("--style-name"), a.get("--trajectory"), a.get("--hip-from"),
                    a.number("--style-weight", 1.0), a.number("--contact-weight", 0.0),
                    a.number("--trajectory-weight", 0.0), a.number("--speed-scale", 1.0)};
  if (!a.error().empty()) return usage_error("transfer", a.error(), kTransferUsage);
  if (spec.content.empty() || !a.has("-o") || a.has("--style") + a.has("--style-name") + a.has("--style-mix") != 1 ||
      !a.positional().empty()) {
    return usage_error("transfer", "--content, -o and one of --style, --style-name or --style-mix are required",
                       kTransferUsage);
  }
  if (a.has("--style-mix")) {
    auto mix = parse_style_mix(a.get("--style-mix"));
    if (!mix.ok()) return usage_error("transfer", "--style-mix: " + mix.message(), kTransferUsage);
    spec.style_mix = std::move(mix).value();
  }
  auto runner = open_runner("transfer", a);
  if (!runner) return 1;
  if (!runner->local()) {
    auto answer = runner->call("/transfer", transfer_body(spec, runner->options));
    return answer ? write_result(*runner, a.get("-o"), *answer) : fail("transfer", runner->error);
  }
  TransferRequest request;
  request.factors = {spec.style_weight, spec.contact_weight, spec.trajectory_weight};
  request.speed_scale = spec.speed_scale;
  request.style.name = spec.style_name;
  MotionInput clip;
  LocalMotion content;
  if (!read_into(*runner, spec.content, &request.content, &content)) return fail("transfer", runner->error);
  if (!spec.style_path.empty()) {
    if (!read_into(*runner, spec.style_path, &clip)) return fail("transfer", runner->error);
    request.style.clip = clip;
  }
  if (!read_mix_into(*runner, spec.style_mix, &request.style)) return fail("transfer", runner->error);
  for (const auto& [path, target] : {std::pair{&spec.trajectory, &request.trajectory}, std::pair{&spec.hip_from, &request.hip_from}}) {
    if (path->empty()) continue;
    if (!read_into(*runner, *path, &clip)) return fail("transfer", runner->error);
    *target = clip;
  }
  auto result = runner->stylizer->transfer(request);
  if (!result.ok()) return fail("transfer", result.message());
  return write_result(*runner, a.get("-o"), result.value(), content);
}

namespace {
const char* kInterpolateUsage =
    "usage: motionstyle interpolate --content A.bvh (--target B.bvh | --style-name NAME | --style-mix A:W,B:W)\n"
    "         --out-dir DIR\n"
    "         [--factor style|contact|trajectory] [--steps N] [--speed-scale F]\n"
    "  Writes DIR/step_00.bvh (.glb for a glTF content) ... for N factor values evenly from 0 to 1\n"
    "  (default: style, 5 steps), all decoded as one batch.\n";

// DIR/step_00.bvh, or .glb when the content is a glTF file.
std::string step_path(const std::string& dir, int i, const std::string& content) {
  char name[32];
  std::snprintf(name, sizeof name, "step_%02d%s", i, is_gltf_path(content) ? ".glb" : ".bvh");
  return (std::filesystem::path(dir) / name).string();
}
}  // namespace

int run_interpolate(const std::vector<std::string>& args) {
  Arguments a(args,
              with_common({"--content", "--target", "--style-name", "--style-mix", "--out-dir", "--factor", "--steps",
                           "--speed-scale"}),
              {"--local"});
  if (a.has("--help")) return std::cout << kInterpolateUsage << kStyleMixUsage << kWhereUsage, 0;
  const int steps = static_cast<int>(a.number("--steps", 5));
  const double speed = a.number("--speed-scale", 1.0);
  const std::string factor = a.get("--factor", "style");
  if (!a.error().empty()) return usage_error("interpolate", a.error(), kInterpolateUsage);
  if (!a.has("--content") || !a.has("--out-dir") || a.has("--target") + a.has("--style-name") + a.has("--style-mix") != 1 ||
      steps < 2 || steps > 64 || (factor != "style" && factor != "contact" && factor != "trajectory") ||
      !a.positional().empty()) {
    return usage_error("interpolate", "--content, --out-dir, one of --target, --style-name or --style-mix, --steps 2..64 "
                       "and --factor style|contact|trajectory", kInterpolateUsage);
  }
  std::vector<StyleMixPart> mix;
  if (a.has("--style-mix")) {
    auto parts = parse_style_mix(a.get("--style-mix"));
    if (!parts.ok()) return usage_error("interpolate", "--style-mix: " + parts.message(), kInterpolateUsage);
    mix = std::move(parts).value();
  }
  // The other factors stay at the transfer defaults: full style, the content's timing and path.
  std::vector<StyleFactors> sweep;
  for (int i = 0; i < steps; ++i) {
    const double t = static_cast<double>(i) / (steps - 1);
    StyleFactors f{1.0, 0.0, 0.0};
    (factor == "style" ? f.style : factor == "contact" ? f.contact : f.trajectory) = t;
    sweep.push_back(f);
  }
  auto runner = open_runner("interpolate", a);
  if (!runner) return 1;
  const std::string dir = a.get("--out-dir");
  if (!runner->local()) {
    json body = {{"speed_scale", speed}, {"steps", json::array()}};
    runner->options.add_to(&body);
    for (const StyleFactors& f : sweep) body["steps"].push_back({{"style", f.style}, {"contact", f.contact}, {"trajectory", f.trajectory}});
    auto content = runner->body_motion(a.get("--content"));
    if (!content.ok()) return fail("interpolate", content.message());
    body["content"] = content.value();
    if (a.has("--target")) {
      auto target = runner->body_motion(a.get("--target"));
      if (!target.ok()) return fail("interpolate", target.message());
      body["target"] = target.value();
    } else if (!mix.empty()) {
      auto target = style_mix_body(mix, runner->options.joint_map);
      if (!target.ok()) return fail("interpolate", target.message());
      body["target"] = target.value();
    } else {
      body["target"] = {{"name", a.get("--style-name")}};
    }
    auto answer = runner->call("/interpolate", body);
    if (!answer) return fail("interpolate", runner->error);
    const json results = answer->value("results", json::array());
    if (results.size() != sweep.size()) return fail("interpolate", "the server answered " + std::to_string(results.size()) + " steps");
    for (int i = 0; i < steps; ++i) {
      if (int code = write_result(*runner, step_path(dir, i, a.get("--content")), results[i]); code != 0) return code;
    }
    return 0;
  }
  InterpolateRequest request;
  LocalMotion content;
  if (!read_into(*runner, a.get("--content"), &request.content, &content)) return fail("interpolate", runner->error);
  if (a.has("--target")) {
    MotionInput target;
    if (!read_into(*runner, a.get("--target"), &target)) return fail("interpolate", runner->error);
    request.target.clip = target;
  } else if (!mix.empty()) {
    if (!read_mix_into(*runner, mix, &request.target)) return fail("interpolate", runner->error);
  } else {
    request.target.name = a.get("--style-name");
  }
  request.speed_scale = speed;
  request.steps = sweep;
  auto result = runner->stylizer->interpolate(request);
  if (!result.ok()) return fail("interpolate", result.message());
  for (int i = 0; i < steps; ++i) {
    if (int code = write_result(*runner, step_path(dir, i, a.get("--content")), result.value()[i], content); code != 0) {
      return code;
    }
  }
  return 0;
}

namespace {
const char* kEditUsage =
    "usage: motionstyle edit-contacts --motion A.bvh -o OUT.bvh (--footstep left|right:START-END ... | --swap-legs)\n"
    "         [--lambda F] [--sigma F] [--iterations N]\n"
    "  Solves the paper's Eq. 6 for the hip velocity that gives the wanted contacts, then decodes it.\n"
    "  A footstep swings in over the ~1/3 s before START and stays planted to END (frames of A).\n";

std::optional<Footstep> parse_footstep(const std::string& text) {
  const size_t colon = text.find(':'), dash = text.find('-', colon == std::string::npos ? 0 : colon);
  if (colon == std::string::npos || dash == std::string::npos) return std::nullopt;
  const std::string foot = text.substr(0, colon);
  if (foot != "left" && foot != "right") return std::nullopt;
  try {
    return Footstep{foot == "left" ? 0 : 1, std::stoi(text.substr(colon + 1, dash - colon - 1)),
                    std::stoi(text.substr(dash + 1))};
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

void report_edit(double before, double after, double precision, double recall) {
  std::cerr << "contacts matching the request: " << before << " of foot-frames before, " << after
            << " after; contact changes: precision " << precision << ", recall " << recall << "\n";
}
}  // namespace

int run_edit_contacts(const std::vector<std::string>& args) {
  Arguments a(args, with_common({"--motion", "--lambda", "--sigma", "--iterations"}), {"--local", "--swap-legs"},
              {"--footstep"});
  if (a.has("--help")) return std::cout << kEditUsage << kWhereUsage, 0;
  ContactEditRequest request;
  request.lambda = a.number("--lambda", request.lambda);
  request.sigma = a.number("--sigma", request.sigma);
  request.iterations = static_cast<int>(a.number("--iterations", request.iterations));
  const bool swap_legs = a.has("--swap-legs");
  if (!a.error().empty()) return usage_error("edit-contacts", a.error(), kEditUsage);
  for (const std::string& text : a.all("--footstep")) {
    auto step = parse_footstep(text);
    if (!step) return usage_error("edit-contacts", "--footstep '" + text + "': expected left|right:START-END", kEditUsage);
    request.footsteps.push_back(*step);
  }
  if (!a.has("--motion") || !a.has("-o") || request.footsteps.empty() != swap_legs || !a.positional().empty()) {
    return usage_error("edit-contacts", "--motion, -o and either --footstep or --swap-legs are required", kEditUsage);
  }
  auto runner = open_runner("edit-contacts", a);
  if (!runner) return 1;
  if (!runner->local()) {
    auto motion = runner->body_motion(a.get("--motion"));
    if (!motion.ok()) return fail("edit-contacts", motion.message());
    json body = {{"motion", motion.value()}, {"lambda", request.lambda}, {"sigma", request.sigma},
                 {"iterations", request.iterations}};
    runner->options.add_to(&body);
    if (swap_legs) body["swap_legs"] = true;
    for (const Footstep& s : request.footsteps) {
      body["footsteps"].push_back({{"foot", s.foot == 0 ? "left" : "right"}, {"start", s.start}, {"end", s.end}});
    }
    auto answer = runner->call("/edit-contacts", body);
    if (!answer) return fail("edit-contacts", runner->error);
    report_edit(answer->value("agreement_before", 0.0), answer->value("agreement_after", 0.0),
                answer->value("contact_precision", 0.0), answer->value("contact_recall", 0.0));
    return write_result(*runner, a.get("-o"), *answer);
  }
  LocalMotion motion;
  if (!read_into(*runner, a.get("--motion"), &request.motion, &motion)) return fail("edit-contacts", runner->error);
  request.swap_legs = swap_legs;
  auto result = runner->stylizer->edit_contacts(request);
  if (!result.ok()) return fail("edit-contacts", result.message());
  const ContactEditResult& r = result.value();
  report_edit(r.agreement_before, r.agreement_after, r.changes.precision(), r.changes.recall());
  return write_result(*runner, a.get("-o"), r.motion, motion);
}

namespace {
const char* kProjectUsage =
    "usage: motionstyle project --motion A.bvh -o OUT.bvh [--speed-scale F] [--hip-from B.bvh]\n"
    "  Encodes and decodes the motion through the manifold (clean-up of other tools' output),\n"
    "  optionally with its hip velocity scaled or replaced by B's (B at least as long).\n";
}  // namespace

int run_project(const std::vector<std::string>& args) {
  Arguments a(args, with_common({"--motion", "--speed-scale", "--hip-from"}), {"--local"});
  if (a.has("--help")) return std::cout << kProjectUsage << kWhereUsage, 0;
  ProjectRequest request;
  request.speed_scale = a.number("--speed-scale", 1.0);
  if (!a.error().empty()) return usage_error("project", a.error(), kProjectUsage);
  if (!a.has("--motion") || !a.has("-o") || !a.positional().empty()) {
    return usage_error("project", "--motion and -o are required", kProjectUsage);
  }
  auto runner = open_runner("project", a);
  if (!runner) return 1;
  if (!runner->local()) {
    json body = {{"speed_scale", request.speed_scale}};
    runner->options.add_to(&body);
    for (const auto& [key, flag] : {std::pair{"motion", "--motion"}, std::pair{"hip_from", "--hip-from"}}) {
      if (!a.has(flag)) continue;
      auto motion = runner->body_motion(a.get(flag));
      if (!motion.ok()) return fail("project", motion.message());
      body[key] = motion.value();
    }
    auto answer = runner->call("/project", body);
    return answer ? write_result(*runner, a.get("-o"), *answer) : fail("project", runner->error);
  }
  LocalMotion motion;
  if (!read_into(*runner, a.get("--motion"), &request.motion, &motion)) return fail("project", runner->error);
  if (a.has("--hip-from")) {
    MotionInput hip;
    if (!read_into(*runner, a.get("--hip-from"), &hip)) return fail("project", runner->error);
    request.hip_from = hip;
  }
  auto result = runner->stylizer->project(request);
  if (!result.ok()) return fail("project", result.message());
  return write_result(*runner, a.get("-o"), result.value(), motion);
}

namespace {
const char* kMetricsUsage =
    "usage: motionstyle metrics --motion A.bvh [--reference B.bvh] [--expect-style NAME]\n"
    "  Prints the motion's quality as JSON (POST /metrics): contact precision and recall against the\n"
    "  reference's contacts (or against those its hip velocity implies), foot skating, the trajectory\n"
    "  error against the reference, and the style the classifier sees.\n";
}  // namespace

int run_metrics(const std::vector<std::string>& args) {
  Arguments a(args, with_common({"--motion", "--reference", "--expect-style"}), {"--local"});
  if (a.has("--help")) return std::cout << kMetricsUsage << kWhereUsage, 0;
  if (!a.error().empty()) return usage_error("metrics", a.error(), kMetricsUsage);
  if (!a.has("--motion") || !a.positional().empty()) return usage_error("metrics", "--motion is required", kMetricsUsage);
  auto runner = open_runner("metrics", a);
  if (!runner) return 1;
  json report;
  if (!runner->local()) {
    json body = json::object();
    runner->options.add_to(&body);
    body.erase("channels");  // Metrics write no motion.
    if (a.has("--expect-style")) body["style"] = a.get("--expect-style");
    for (const auto& [key, flag] : {std::pair{"motion", "--motion"}, std::pair{"reference", "--reference"}}) {
      if (!a.has(flag)) continue;
      auto motion = runner->body_motion(a.get(flag));
      if (!motion.ok()) return fail("metrics", motion.message());
      body[key] = motion.value();
    }
    auto answer = runner->call("/metrics", body);
    if (!answer) return fail("metrics", runner->error);
    report = *answer;
  } else {
    MotionInput motion;
    std::optional<MotionInput> reference;
    if (!read_into(*runner, a.get("--motion"), &motion)) return fail("metrics", runner->error);
    if (a.has("--reference")) {
      reference.emplace();
      if (!read_into(*runner, a.get("--reference"), &*reference)) return fail("metrics", runner->error);
    }
    auto result = quality_report(*runner->stylizer, motion, reference, a.get("--expect-style"));
    if (!result.ok()) return fail("metrics", result.message());
    report = result.value();
  }
  std::cout << report.dump(2) << "\n";
  return 0;
}


namespace {
const char* kStylesUsage =
    "usage: motionstyle styles [--json]\n"
    "  Lists the named styles (GET /styles): each name, its clip's length, and whether the networks\n"
    "  learnt it or it is a style by example (its bundled takes fitted toward: slower). --json: the\n"
    "  server's answer as it is.\n";
}  // namespace

int run_styles(const std::vector<std::string>& args) {
  Arguments a(args, with_common({}), {"--local", "--json"});
  if (a.has("--help")) return std::cout << kStylesUsage << kWhereUsage, 0;
  if (!a.error().empty()) return usage_error("styles", a.error(), kStylesUsage);
  if (!a.positional().empty()) return usage_error("styles", "no positional arguments", kStylesUsage);
  auto runner = open_runner("styles", a);
  if (!runner) return 1;
  json list = json::array();
  if (runner->local()) {
    for (const std::string& name : runner->stylizer->style_names()) {
      list.push_back({{"name", name}, {"seconds", runner->stylizer->style_seconds(name)},
                      {"learnt", runner->stylizer->style_learnt(name)}});
    }
  } else {
    const ServerReply reply = runner->pool->get("/styles");
    if (reply.status != 200) return fail("styles", reply_error(reply));
    const json answer = json::parse(reply.body, nullptr, false);
    if (answer.is_discarded() || !answer.contains("styles")) return fail("styles", reply.server + " answered no styles");
    list = answer["styles"];
  }
  if (a.has("--json")) {
    std::cout << json{{"styles", list}}.dump(2) << "\n";
    return 0;
  }
  for (const json& style : list) {
    std::printf("%-14s %5.1f s  %s\n", style.value("name", "").c_str(), style.value("seconds", 0.0),
                style.value("learnt", true) ? "learnt" : "by example");
  }
  return 0;
}

}  // namespace motionstyle
