#include "client/engine_commands.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

#include "client/joint_map.h"
#include "core/motion/bvh.h"
#include "core/nn/threads.h"
#include "core/stylize/stylizer.h"

namespace motionstyle {
namespace {

// --name value pairs and bare flags, checked against what each command accepts.
class Arguments {
 public:
  Arguments(const std::vector<std::string>& args, const std::vector<std::string>& flags,
            const std::vector<std::string>& repeatable = {}) {
    for (size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      if (a == "--local" || a == "--help" || a == "-h") {
        bare_.push_back(a);
      } else if (std::find(flags.begin(), flags.end(), a) != flags.end() && i + 1 < args.size()) {
        if (std::find(repeatable.begin(), repeatable.end(), a) != repeatable.end()) {
          repeated_[a].push_back(args[++i]);
        } else {
          values_[a] = args[++i];
        }
      } else {
        error_ = "unexpected argument '" + a + "'";
        return;
      }
    }
  }
  const std::string& error() const { return error_; }
  bool has(const std::string& flag) const {
    return values_.count(flag) || std::find(bare_.begin(), bare_.end(), flag) != bare_.end();
  }
  std::string get(const std::string& flag, const std::string& fallback = "") const {
    auto it = values_.find(flag);
    return it == values_.end() ? fallback : it->second;
  }
  std::vector<std::string> all(const std::string& flag) const {
    auto it = repeated_.find(flag);
    return it == repeated_.end() ? std::vector<std::string>{} : it->second;
  }
  // A number, or `fallback`; sets error() when it is not one.
  double number(const std::string& flag, double fallback) {
    if (!values_.count(flag)) return fallback;
    char* end = nullptr;
    const double v = std::strtod(values_[flag].c_str(), &end);
    if (end == values_[flag].c_str() || *end != '\0') error_ = flag + ": '" + values_[flag] + "' is not a number";
    return v;
  }

 private:
  std::map<std::string, std::string> values_;
  std::map<std::string, std::vector<std::string>> repeated_;
  std::vector<std::string> bare_;
  std::string error_;
};

const std::vector<std::string> kCommonFlags = {"--models", "--joint-map", "--threads", "-o", "--server"};

std::vector<std::string> with_common(std::vector<std::string> flags) {
  flags.insert(flags.end(), kCommonFlags.begin(), kCommonFlags.end());
  return flags;
}

int usage_error(const std::string& command, const std::string& message, const char* usage) {
  std::cerr << "motionstyle " << command << ": " << message << "\n" << usage;
  return 2;
}

// What every engine command needs: the engine, and the clips read with the joint map.
struct Session {
  std::shared_ptr<const Stylizer> stylizer;
  JointNameMap names;
  std::string error;

  std::optional<MotionInput> read(const std::string& path) {
    auto clip = read_bvh_file(path);
    if (!clip.ok()) {
      error = path + ": " + clip.message();
      return std::nullopt;
    }
    return MotionInput{std::move(clip).value(), names};
  }
};

// Loads the engine for --local; remote calls come with the server.
std::optional<Session> open_session(const std::string& command, Arguments& a) {
  if (!a.has("--local")) {
    std::cerr << "motionstyle " << command
              << ": only --local (the engine in-process) is available in this version; remote calls "
                 "to a motionstyle-server (--server URL) are not implemented yet\n";
    return std::nullopt;
  }
  Session s;
  if (a.has("--joint-map")) {
    auto map = read_joint_map(a.get("--joint-map"));
    if (!map.ok()) {
      std::cerr << "motionstyle " << command << ": " << map.message() << "\n";
      return std::nullopt;
    }
    s.names = map.value();
  }
  nn::configure_threads(static_cast<int>(a.number("--threads", 2)));
  auto stylizer = Stylizer::Load(a.get("--models", "models/default"));
  if (!stylizer.ok()) {
    std::cerr << "motionstyle " << command << ": " << stylizer.message() << "\n";
    return std::nullopt;
  }
  s.stylizer = stylizer.value();
  return s;
}

int write_output(const std::string& command, const std::string& path, const StylizedMotion& motion) {
  if (Status s = write_bvh_file(path, motion.clip); !s.ok()) {
    std::cerr << "motionstyle " << command << ": " << s.message() << "\n";
    return 1;
  }
  int steps[2] = {0, 0};
  for (size_t f = 1; f < motion.contacts.size(); ++f)
    for (int foot = 0; foot < 2; ++foot) steps[foot] += motion.contacts[f][foot] && !motion.contacts[f - 1][foot];
  std::cerr << "wrote " << path << ": " << motion.clip.frames << " frames at " << motion.clip.fps() << " fps, "
            << steps[0] << " left and " << steps[1] << " right touch-downs\n";
  return 0;
}

int fail(const std::string& command, const std::string& message) {
  std::cerr << "motionstyle " << command << ": " << message << "\n";
  return 1;
}

const char* kTransferUsage =
    "usage: motionstyle transfer --content A.bvh (--style B.bvh | --style-name NAME) -o OUT.bvh --local\n"
    "         [--style-weight F] [--contact-weight F] [--trajectory-weight F] [--trajectory C.bvh]\n"
    "         [--speed-scale F] [--hip-from D.bvh] [--models DIR] [--joint-map MAP.json] [--threads N]\n"
    "  Weights interpolate each factor from the content's (0) to the target's (1); defaults 1, 0, 0.\n"
    "  Named styles are the clips in DIR/styles (active, elderly, exhausted, feminine, ...).\n";

}  // namespace

int run_transfer(const std::vector<std::string>& args) {
  Arguments a(args, with_common({"--content", "--style", "--style-name", "--style-weight", "--contact-weight",
                                 "--trajectory-weight", "--trajectory", "--speed-scale", "--hip-from"}));
  if (a.has("--help") || a.has("-h")) return std::cout << kTransferUsage, 0;
  TransferRequest request;
  request.factors = {a.number("--style-weight", 1.0), a.number("--contact-weight", 0.0),
                     a.number("--trajectory-weight", 0.0)};
  request.speed_scale = a.number("--speed-scale", 1.0);
  if (!a.error().empty()) return usage_error("transfer", a.error(), kTransferUsage);
  if (!a.has("--content") || !a.has("-o") || a.has("--style") == a.has("--style-name")) {
    return usage_error("transfer", "--content, -o and one of --style or --style-name are required", kTransferUsage);
  }
  auto session = open_session("transfer", a);
  if (!session) return 1;
  auto content = session->read(a.get("--content"));
  if (!content) return fail("transfer", session->error);
  request.content = *content;
  if (a.has("--style")) {
    auto style = session->read(a.get("--style"));
    if (!style) return fail("transfer", session->error);
    request.style.clip = *style;
  } else {
    request.style.name = a.get("--style-name");
  }
  for (const auto& [flag, target] : {std::pair{"--trajectory", &request.trajectory}, std::pair{"--hip-from", &request.hip_from}}) {
    if (!a.has(flag)) continue;
    auto clip = session->read(a.get(flag));
    if (!clip) return fail("transfer", session->error);
    *target = *clip;
  }
  auto result = session->stylizer->transfer(request);
  if (!result.ok()) return fail("transfer", result.message());
  return write_output("transfer", a.get("-o"), result.value());
}

namespace {
const char* kInterpolateUsage =
    "usage: motionstyle interpolate --content A.bvh (--target B.bvh | --style-name NAME) --out-dir DIR --local\n"
    "         [--factor style|contact|trajectory] [--steps N] [--speed-scale F] [--models DIR] ...\n"
    "  Writes DIR/step_00.bvh ... for N factor values evenly from 0 to 1 (default: style, 5 steps),\n"
    "  all decoded as one batch.\n";
}  // namespace

int run_interpolate(const std::vector<std::string>& args) {
  Arguments a(args, with_common({"--content", "--target", "--style-name", "--out-dir", "--factor", "--steps", "--speed-scale"}));
  if (a.has("--help") || a.has("-h")) return std::cout << kInterpolateUsage, 0;
  const int steps = static_cast<int>(a.number("--steps", 5));
  const double speed = a.number("--speed-scale", 1.0);
  const std::string factor = a.get("--factor", "style");
  if (!a.error().empty()) return usage_error("interpolate", a.error(), kInterpolateUsage);
  if (!a.has("--content") || !a.has("--out-dir") || a.has("--target") == a.has("--style-name") || steps < 2 ||
      steps > 64 || (factor != "style" && factor != "contact" && factor != "trajectory")) {
    return usage_error("interpolate", "--content, --out-dir, one of --target or --style-name, --steps 2..64 and "
                       "--factor style|contact|trajectory", kInterpolateUsage);
  }
  auto session = open_session("interpolate", a);
  if (!session) return 1;
  InterpolateRequest request;
  auto content = session->read(a.get("--content"));
  if (!content) return fail("interpolate", session->error);
  request.content = *content;
  if (a.has("--target")) {
    auto target = session->read(a.get("--target"));
    if (!target) return fail("interpolate", session->error);
    request.target.clip = *target;
  } else {
    request.target.name = a.get("--style-name");
  }
  request.speed_scale = speed;
  for (int i = 0; i < steps; ++i) {
    const double t = static_cast<double>(i) / (steps - 1);
    // The other factors stay at the transfer defaults: full style, the content's timing and path.
    StyleFactors f{1.0, 0.0, 0.0};
    if (factor == "style") f.style = t;
    if (factor == "contact") f.contact = t;
    if (factor == "trajectory") f.trajectory = t;
    request.steps.push_back(f);
  }
  auto result = session->stylizer->interpolate(request);
  if (!result.ok()) return fail("interpolate", result.message());
  std::filesystem::create_directories(a.get("--out-dir"));
  for (int i = 0; i < steps; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "step_%02d.bvh", i);
    if (int code = write_output("interpolate", (std::filesystem::path(a.get("--out-dir")) / name).string(),
                                result.value()[i]); code != 0) {
      return code;
    }
  }
  return 0;
}

namespace {
const char* kEditUsage =
    "usage: motionstyle edit-contacts --motion A.bvh -o OUT.bvh --local\n"
    "         (--footstep left|right:START-END ... | --swap-legs)\n"
    "         [--lambda F] [--sigma F] [--iterations N] [--models DIR] ...\n"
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
}  // namespace

int run_edit_contacts(const std::vector<std::string>& args) {
  std::vector<std::string> flags = with_common({"--motion", "--footstep", "--lambda", "--sigma", "--iterations"});
  std::vector<std::string> filtered;
  bool swap_legs = false;
  for (const std::string& s : args) {
    if (s == "--swap-legs") swap_legs = true;
    else filtered.push_back(s);
  }
  Arguments a(filtered, flags, {"--footstep"});
  if (a.has("--help") || a.has("-h")) return std::cout << kEditUsage, 0;
  ContactEditRequest request;
  request.lambda = a.number("--lambda", request.lambda);
  request.sigma = a.number("--sigma", request.sigma);
  request.iterations = static_cast<int>(a.number("--iterations", request.iterations));
  if (!a.error().empty()) return usage_error("edit-contacts", a.error(), kEditUsage);
  for (const std::string& text : a.all("--footstep")) {
    auto step = parse_footstep(text);
    if (!step) return usage_error("edit-contacts", "--footstep '" + text + "': expected left|right:START-END", kEditUsage);
    request.footsteps.push_back(*step);
  }
  if (!a.has("--motion") || !a.has("-o") || (request.footsteps.empty() != swap_legs)) {
    return usage_error("edit-contacts", "--motion, -o and either --footstep or --swap-legs are required", kEditUsage);
  }
  auto session = open_session("edit-contacts", a);
  if (!session) return 1;
  auto motion = session->read(a.get("--motion"));
  if (!motion) return fail("edit-contacts", session->error);
  request.motion = *motion;
  if (swap_legs) {
    auto own = session->stylizer->contacts(*motion);
    if (!own.ok()) return fail("edit-contacts", own.message());
    ContactLabels swapped = own.value();
    for (auto& c : swapped) std::swap(c[0], c[1]);
    request.contacts = swapped;
  }
  auto result = session->stylizer->edit_contacts(request);
  if (!result.ok()) return fail("edit-contacts", result.message());
  const ContactEditResult& r = result.value();
  std::cerr << "contacts matching the request: " << r.agreement_before << " of foot-frames before, "
            << r.agreement_after << " after; contact changes: precision " << r.changes.precision() << ", recall "
            << r.changes.recall() << "\n";
  return write_output("edit-contacts", a.get("-o"), r.motion);
}

namespace {
const char* kProjectUsage =
    "usage: motionstyle project --motion A.bvh -o OUT.bvh --local [--speed-scale F] [--hip-from B.bvh]\n"
    "         [--models DIR] [--joint-map MAP.json] [--threads N]\n"
    "  Encodes and decodes the motion through the manifold (clean-up of other tools' output),\n"
    "  optionally with its hip velocity scaled or replaced by B's (B at least as long).\n";
}  // namespace

int run_project(const std::vector<std::string>& args) {
  Arguments a(args, with_common({"--motion", "--speed-scale", "--hip-from"}));
  if (a.has("--help") || a.has("-h")) return std::cout << kProjectUsage, 0;
  ProjectRequest request;
  request.speed_scale = a.number("--speed-scale", 1.0);
  if (!a.error().empty()) return usage_error("project", a.error(), kProjectUsage);
  if (!a.has("--motion") || !a.has("-o")) return usage_error("project", "--motion and -o are required", kProjectUsage);
  auto session = open_session("project", a);
  if (!session) return 1;
  auto motion = session->read(a.get("--motion"));
  if (!motion) return fail("project", session->error);
  request.motion = *motion;
  if (a.has("--hip-from")) {
    auto hip = session->read(a.get("--hip-from"));
    if (!hip) return fail("project", session->error);
    request.hip_from = *hip;
  }
  auto result = session->stylizer->project(request);
  if (!result.ok()) return fail("project", result.message());
  return write_output("project", a.get("-o"), result.value());
}

}  // namespace motionstyle
