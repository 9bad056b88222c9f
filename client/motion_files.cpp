#include "client/motion_files.h"

#include "client/arguments.h"
#include "client/joint_map.h"
#include "core/motion/base64.h"
#include "core/motion/rig_presets.h"
#include "core/motion/text_file.h"

namespace motionstyle {
namespace {

using nlohmann::json;

bool ends_with(const std::string& text, const std::string& tail) {
  if (text.size() < tail.size()) return false;
  for (size_t i = 0; i < tail.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(text[text.size() - tail.size() + i])) != tail[i]) return false;
  }
  return true;
}

// A clip (BVH or glTF bytes) as the file `path` asks for.
Result<std::string> file_for_path(const std::string& path, const Clip& clip, ChannelLayout layout) {
  if (ends_with(path, ".glb")) return format_glb(clip);
  if (ends_with(path, ".gltf")) {
    return Status::Error(ErrorCode::kInvalidArgument, "-o", path + ": a .gltf answer needs a .gltf input; write .glb");
  }
  return format_bvh(layout == ChannelLayout::kRotations ? with_rotation_channels(clip) : clip);
}

}  // namespace

void MotionFileOptions::add_to(json* body) const {
  if (import.up_axis != UpAxis::kAuto) (*body)["up_axis"] = std::string(up_axis_name(import.up_axis));
  if (import.units) (*body)["units"] = std::string(length_unit_name(*import.units));
  if (import.rig != "auto") (*body)["rig"] = import.rig;
  if (layout != ChannelLayout::kInput) (*body)["channels"] = std::string(channel_layout_name(layout));
  if (!animation.empty()) (*body)["animation"] = animation;  // The server reads a number as an index.
  if (loop != LoopMode::kAuto) (*body)["loop"] = loop == LoopMode::kLoop;
}

Result<MotionFileOptions> motion_file_options(Arguments& a) {
  MotionFileOptions options;
  const auto up = up_axis_from_name(a.get("--up-axis", "auto"));
  if (!up) return Status::Error(ErrorCode::kInvalidArgument, "--up-axis", "--up-axis must be auto, y or z");
  options.import.up_axis = *up;
  const std::string units = a.get("--units", "auto");
  if (units != "auto" && !length_unit_from_name(units)) {
    return Status::Error(ErrorCode::kInvalidArgument, "--units",
                         "--units must be auto, a unit (cm, m, mm, dm, in, ft, cmu) or centimetres per file unit");
  }
  options.import.units = length_unit_from_name(units);
  options.import.rig = a.get("--rig", "auto");
  if (!is_rig_choice(options.import.rig)) {
    return Status::Error(ErrorCode::kInvalidArgument, "--rig", "--rig must be one of " + rig_choices());
  }
  const auto layout = channel_layout_from_name(a.get("--channels", "input"));
  if (!layout) return Status::Error(ErrorCode::kInvalidArgument, "--channels", "--channels must be input or rotations");
  options.layout = *layout;
  if (a.has("--joint-map")) {
    auto map = read_joint_map_json(a.get("--joint-map"));
    if (!map.ok()) return map.status();
    options.joint_map = map.value();
    auto names = read_joint_map(a.get("--joint-map"));
    if (!names.ok()) return names.status();
    options.import.joint_map = names.value();
  }
  const std::string loop = a.get("--loop", "auto");
  if (loop != "auto" && loop != "yes" && loop != "no") {
    return Status::Error(ErrorCode::kInvalidArgument, "--loop", "--loop must be auto, yes or no");
  }
  options.loop = loop == "yes" ? LoopMode::kLoop : loop == "no" ? LoopMode::kNotLoop : LoopMode::kAuto;
  options.animation = a.get("--animation");
  if (a.has("--animation") && options.animation.empty()) {
    return Status::Error(ErrorCode::kInvalidArgument, "--animation", "--animation needs a glTF animation's name or index");
  }
  return options;
}

Result<json> motion_body(const std::string& path, const json& joint_map) {
  auto bytes = read_text_file(path);
  if (!bytes.ok()) return bytes.status();
  json motion = is_gltf_path(path) ? json{{"gltf", base64_encode(bytes.value())}} : json{{"bvh", std::move(bytes).value()}};
  if (joint_map.is_object()) motion["joint_map"] = joint_map;
  return motion;
}

Result<LocalMotion> read_local_motion(const std::string& path, const MotionFileOptions& options) {
  LocalMotion out;
  auto clip = read_clip_file(path, &out.gltf, {options.animation, -1});
  if (!clip.ok()) return clip.status();
  auto imported = import_clip(std::move(clip).value(), options.import);
  if (!imported.ok()) return Status::Error(path + ": " + imported.message());
  out.input = {std::move(imported.value().clip), std::move(imported.value().names), options.loop};
  out.report = imported.value().report;
  return out;
}

Result<std::string> local_answer_file(const std::string& path, const Clip& answer, const LocalMotion& from,
                                      ChannelLayout layout) {
  const Clip back = export_clip(answer, from.report);
  // A glTF answer to a glTF clip goes into a copy of its file, when the extensions agree.
  if (from.gltf && ((ends_with(path, ".glb") && source_is_binary(*from.gltf)) ||
                    (ends_with(path, ".gltf") && !source_is_binary(*from.gltf)))) {
    return write_gltf_answer(*from.gltf, back);
  }
  return file_for_path(path, back, layout);
}

Result<std::string> remote_answer_file(const std::string& path, const json& motion, ChannelLayout layout) {
  if (motion.contains("gltf") && motion["gltf"].is_string()) {
    auto bytes = base64_decode(motion["gltf"].get_ref<const std::string&>());
    if (!bytes) return Status::Error("the server's glTF answer is not base64");
    if ((ends_with(path, ".glb") && is_glb(*bytes)) || (ends_with(path, ".gltf") && !is_glb(*bytes))) return *bytes;
    auto clip = parse_gltf(*bytes);
    if (!clip.ok()) return Status::Error("the server's glTF answer: " + clip.message());
    return file_for_path(path, clip.value().clip, layout);
  }
  if (!motion.contains("bvh") || !motion["bvh"].is_string()) return Status::Error("the server's answer has no motion");
  if (!is_gltf_path(path)) return motion["bvh"].get<std::string>();  // Already in the asked layout.
  auto clip = parse_bvh(motion["bvh"].get_ref<const std::string&>());
  if (!clip.ok()) return Status::Error("the server's BVH answer: " + clip.message());
  return file_for_path(path, clip.value(), layout);
}

}  // namespace motionstyle
