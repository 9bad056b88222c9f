#include "client/request_bodies.h"


namespace motionstyle {

using nlohmann::json;

Result<json> transfer_body(const TransferSpec& spec, const MotionFileOptions& options) {
  const json& joint_map = options.joint_map;
  json body;
  options.add_to(&body);
  auto content = motion_body(spec.content, joint_map);
  if (!content.ok()) return content.status();
  body["content"] = std::move(content).value();
  if (!spec.style_path.empty()) {
    auto style = motion_body(spec.style_path, joint_map);
    if (!style.ok()) return style.status();
    body["style"] = std::move(style).value();
  } else {
    body["style"] = {{"name", spec.style_name}};
  }
  for (const auto& [key, path] : {std::pair{"trajectory", &spec.trajectory}, std::pair{"hip_from", &spec.hip_from}}) {
    if (path->empty()) continue;
    auto motion = motion_body(*path, joint_map);
    if (!motion.ok()) return motion.status();
    body[key] = std::move(motion).value();
  }
  body["factors"] = {{"style", spec.style_weight}, {"contact", spec.contact_weight}, {"trajectory", spec.trajectory_weight}};
  body["speed_scale"] = spec.speed_scale;
  return body;
}

}  // namespace motionstyle
