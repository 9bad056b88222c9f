#include "client/inspect.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "client/joint_map.h"
#include "client/motion_files.h"
#include "core/motion/rig_presets.h"
#include "client/svg_plot.h"
#include "core/motion/bvh.h"
#include "core/motion/gltf.h"
#include "core/motion/kinematics.h"
#include "core/motion/loop.h"
#include "core/motion/treadmill.h"

namespace motionstyle {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

int touch_downs(const ContactLabels& contacts, int foot) {
  int n = 0;
  for (size_t f = 1; f < contacts.size(); ++f) n += !contacts[f - 1][foot] && contacts[f][foot];
  return n;
}

std::string percent(const ContactLabels& contacts, int foot) {
  double down = 0;
  for (const auto& c : contacts) down += c[foot];
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%.0f%%", contacts.empty() ? 0 : 100 * down / contacts.size());
  return buffer;
}

const char* kUsage =
    "usage: motionstyle inspect CLIP [--json] [--plot OUT.svg] [--joint-map MAP.json] [--rig NAME]\n"
    "         [--up-axis auto|y|z] [--units auto|UNIT|CM] [--animation NAME|INDEX]\n"
    "  Summarises a clip (BVH, or glTF by extension: .glb, .gltf): frames, rate, joints, the rig, up axis\n"
    "  and units it is read as, hip path, foot contacts; for glTF, where the rig is and the file's animations.\n"
    "  --json        print the summary as JSON (frames, fps, joints, contacts per frame, ...)\n"
    "  --plot FILE   write the paper's Fig. 2 for the clip: hip velocity and contact bars\n"
    "  --joint-map F JSON object mapping model joint names to this rig's names\n"
    "  --rig NAME    auto (default), " "bandai-namco, mixamo, cmu, unreal, rigify or blender\n"
    "  --up-axis A   auto (default: read off the body), y or z\n"
    "  --units U     auto (default: read off the body's size), cm, m, mm, dm, in, ft, cmu, or cm per unit\n"
    "  --animation A glTF: the animation to read, by name or index (default: the first that moves the rig)\n";

// A glTF file's rig and animations, as lines of the text report.
std::string gltf_text(const GltfContents& contents) {
  std::string out = "  glTF rig: " + contents.skeleton + "\n  glTF animations (--animation NAME|INDEX reads another):\n";
  char line[64];
  for (const GltfAnimationSummary& a : contents.animations) {
    std::snprintf(line, sizeof line, a.duration >= 0 ? "%.2f s" : "duration unknown", a.duration);
    out += "    " + std::to_string(a.index) + " \"" + a.name + "\" " + line + (a.index == contents.animation ? "  (read)" : "") + "\n";
  }
  return out;
}

nlohmann::json gltf_json(const GltfContents& contents) {
  nlohmann::json animations = nlohmann::json::array();
  for (const GltfAnimationSummary& a : contents.animations) {
    animations.push_back({{"index", a.index}, {"name", a.name},
                          {"duration_s", a.duration >= 0 ? nlohmann::json(a.duration) : nlohmann::json()}});
  }
  return {{"rig", contents.skeleton}, {"animation", contents.animation}, {"animations", animations}};
}

}  // namespace

InspectReport inspect_clip(const std::string& file, const Clip& clip, const JointNameMap& names) {
  InspectReport report;
  report.file = file;
  report.frames = clip.frames;
  report.fps = clip.fps();
  report.channels = clip.skeleton->channel_count();
  for (const auto& joint : clip.skeleton->joints()) report.joints.push_back(joint.name);
  for (const std::string& model_name : model_joint_names()) {
    if (model_name == "joint_Root") continue;  // The scene root is optional.
    const std::string_view user_name = names.user_name(model_name);
    if (clip.skeleton->find(user_name) < 0) report.missing_joints.emplace_back(user_name);
  }
  if (!report.missing_joints.empty()) return report;

  const BodyJoints body = BodyJoints::Resolve(*clip.skeleton, names).value();
  const GlobalPoses poses = forward_kinematics(clip);
  const RootTrajectory root = compute_root_trajectory(poses, body, clip.frame_time);
  GlobalPoses walked = poses;
  if (const auto belt = walk_off_treadmill(&walked, body, clip.frame_time)) report.in_place_stride_cm_s = length(*belt);
  report.hip = compute_hip_velocity(walked, body, compute_root_trajectory(walked, body, clip.frame_time));
  if (const auto cycle = find_loop(clip, names)) {
    report.loop_frames = cycle->frames;
    const double seconds = clip.frames * clip.frame_time;
    report.restyled_as_loop = seconds >= kShortestLoopSeconds && seconds < kLoopBelowSeconds;
  }
  report.contacts = detect_contacts(walked, body, clip.frame_time);
  report.hip_height_cm = hip_height(*clip.skeleton, names).value();
  double path = 0;
  for (int f = 1; f < clip.frames; ++f) {
    path += std::hypot(root.positions[f].x - root.positions[f - 1].x,
                       root.positions[f].z - root.positions[f - 1].z);
  }
  report.path_length_cm = path;
  report.turn_degrees = (root.yaw.back() - root.yaw.front()) * kRadToDeg;
  report.mean_speed_cm_s = clip.frames > 1 ? path / ((clip.frames - 1) * clip.frame_time) : 0.0;
  report.steps_left = touch_downs(report.contacts, 0);
  report.steps_right = touch_downs(report.contacts, 1);
  return report;
}

std::string report_text(const InspectReport& r) {
  char line[512];
  std::string out = r.file + "\n";
  std::snprintf(line, sizeof line, "  %d frames at %.2f fps (%.2f s), %zu joints, %d channels\n",
                r.frames, r.fps, r.frames / r.fps, r.joints.size(), r.channels);
  out += line;
  if (!r.missing_joints.empty()) {
    out += "  not usable by the model: missing joints:";
    for (const std::string& name : r.missing_joints) out += " " + name;
    out += "\n  (a rig with other names can be mapped with --joint-map)\n";
    return out;
  }
  std::snprintf(line, sizeof line, "  skeleton: has every model joint; straight-leg hip height %.1f cm\n",
                *r.hip_height_cm);
  out += line;
  if (!r.rig.empty()) out += "  read as: " + r.rig + " rig, " + r.up_axis + " up, lengths in " + r.units + "\n";
  std::snprintf(line, sizeof line,
                "  hips travel %.0f cm at %.0f cm/s on average, facing turns %+.0f degrees\n",
                *r.path_length_cm, *r.mean_speed_cm_s, *r.turn_degrees);
  out += line;
  if (r.loop_frames) {
    std::snprintf(line, sizeof line, "  loop: its last pose meets its first (a cycle of %d frames); %s\n", *r.loop_frames,
                  r.restyled_as_loop ? "restyled as a loop" : "restyled as a clip unless --loop yes (its length)");
    out += line;
  }
  if (r.in_place_stride_cm_s) {
    std::snprintf(line, sizeof line,
                  "  in place: the feet stride under the hips at %.0f cm/s, as on a treadmill; read walked off it\n",
                  *r.in_place_stride_cm_s);
    out += line;
  }
  std::snprintf(line, sizeof line,
                "  contacts: left foot down %s of frames (%d touch-downs), right %s (%d)\n",
                percent(r.contacts, 0).c_str(), r.steps_left, percent(r.contacts, 1).c_str(),
                r.steps_right);
  out += line;
  return out;
}

std::string report_json(const InspectReport& r) {
  nlohmann::json j;
  j["file"] = r.file;
  j["frames"] = r.frames;
  j["fps"] = r.fps;
  j["duration_s"] = r.frames / r.fps;
  j["channels"] = r.channels;
  j["joints"] = r.joints;
  j["missing_joints"] = r.missing_joints;
  if (!r.rig.empty()) j["input"] = {{"rig", r.rig}, {"up_axis", r.up_axis}, {"units", r.units}};
  if (r.missing_joints.empty()) {
    j["hip_height_cm"] = *r.hip_height_cm;
    j["path_length_cm"] = *r.path_length_cm;
    j["turn_degrees"] = *r.turn_degrees;
    j["mean_speed_cm_s"] = *r.mean_speed_cm_s;
    j["in_place_stride_cm_s"] = r.in_place_stride_cm_s ? nlohmann::json(*r.in_place_stride_cm_s) : nlohmann::json();
    j["loop"] = r.loop_frames ? nlohmann::json{{"cycle_frames", *r.loop_frames}, {"restyled_as_loop", r.restyled_as_loop}}
                              : nlohmann::json();
    j["touch_downs"] = {{"left", r.steps_left}, {"right", r.steps_right}};
    nlohmann::json contacts = nlohmann::json::array();
    for (const auto& c : r.contacts) contacts.push_back({c[0], c[1]});
    j["contacts"] = std::move(contacts);
    nlohmann::json hip = nlohmann::json::array();
    for (int f = 0; f < r.hip.frames(); ++f) {
      const Vec3& v = r.hip.velocity[f];
      hip.push_back({v.x, v.y, v.z, r.hip.yaw_rate[f]});
    }
    j["hip_velocity"] = std::move(hip);  // Per frame: x (left), y, z (forward) cm/frame, yaw rate.
  } else {
    j["contacts"] = nullptr;
  }
  return j.dump() + "\n";
}

int run_inspect(const std::vector<std::string>& args) {
  std::string file, plot_path, map_path, rig = "auto", up = "auto", units = "auto", animation;
  bool json = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--json") {
      json = true;
    } else if ((a == "--plot" || a == "--joint-map" || a == "--rig" || a == "--up-axis" || a == "--units" ||
                a == "--animation") &&
               i + 1 < args.size()) {
      (a == "--plot"        ? plot_path
       : a == "--joint-map" ? map_path
       : a == "--rig"       ? rig
       : a == "--up-axis"   ? up
       : a == "--units"     ? units
                            : animation) = args[++i];
    } else if (a == "-h" || a == "--help") {
      std::cout << kUsage;
      return 0;
    } else if (!a.empty() && a[0] != '-' && file.empty()) {
      file = a;
    } else {
      std::cerr << "motionstyle inspect: unexpected argument '" << a << "'\n" << kUsage;
      return 2;
    }
  }
  if (file.empty()) {
    std::cerr << kUsage;
    return 2;
  }
  ImportOptions options;
  const auto up_axis = up_axis_from_name(up);
  if (!up_axis || !is_rig_choice(rig) || (units != "auto" && !length_unit_from_name(units))) {
    std::cerr << "motionstyle inspect: --up-axis is auto, y or z; --units auto, a unit (cm, m, mm, dm, in, ft, cmu) or cm per file unit; --rig one of " << rig_choices()
              << "\n";
    return 2;
  }
  options.up_axis = *up_axis;
  options.units = length_unit_from_name(units);
  options.rig = rig;
  if (!map_path.empty()) {
    auto map = read_joint_map(map_path);
    if (!map.ok()) {
      std::cerr << "motionstyle inspect: " << map.message() << "\n";
      return 1;
    }
    options.joint_map = map.value();
  }
  std::shared_ptr<const GltfSource> gltf;
  auto clip = read_clip_file(file, &gltf, {animation, -1});
  if (!clip.ok()) {
    std::cerr << "motionstyle inspect: " << clip.message() << "\n";
    return 1;
  }
  // Read as the engine reads it: under its rig's names, turned Y-up. A clip the engine refuses
  // is summarised as it is, with what it lacks.
  auto imported = import_clip(clip.value(), options);
  InspectReport report;
  if (imported.ok()) {
    report = inspect_clip(file, imported.value().clip, imported.value().names);
    report.rig = imported.value().report.rig;
    report.up_axis = std::string(up_axis_name(imported.value().report.up_axis));
    report.units = std::string(length_unit_name(imported.value().report.unit));
  } else {
    report = inspect_clip(file, clip.value(), options.joint_map.value_or(JointNameMap()));
    if (report.missing_joints.empty()) {
      std::cerr << "motionstyle inspect: " << file << ": " << imported.message() << "\n";
      return 1;
    }
  }
  if (json) {
    nlohmann::json out = nlohmann::json::parse(report_json(report));
    if (gltf) out["gltf"] = gltf_json(source_contents(*gltf));
    std::cout << out.dump() << "\n";
  } else {
    std::cout << report_text(report) << (gltf ? gltf_text(source_contents(*gltf)) : "");
  }
  if (!plot_path.empty()) {
    if (!report.missing_joints.empty()) {
      std::cerr << "motionstyle inspect: cannot plot a clip that lacks model joints\n";
      return 1;
    }
    HipContactPlot plot{file, clip.value().frame_time, report.hip, report.contacts};
    std::ofstream out(plot_path);
    out << render_hip_contact_svg(plot);
    if (!out) {
      std::cerr << "motionstyle inspect: cannot write " << plot_path << "\n";
      return 1;
    }
  }
  return 0;
}

}  // namespace motionstyle
