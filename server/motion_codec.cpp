#include "server/motion_codec.h"

#include <map>

#include "core/motion/bvh.h"
#include "server/json_fields.h"

namespace motionstyle::server {

MotionInput read_motion(const nlohmann::json& value, const std::string& field) {
  require_fields(value, field, {"bvh", "joint_map"});
  if (!value.contains("bvh") || !value.at("bvh").is_string()) {
    throw bad_field(join(field, "bvh"), "'" + join(field, "bvh") + "' must be a string of BVH text");
  }
  auto clip = parse_bvh(value.at("bvh").get_ref<const std::string&>());
  if (!clip.ok()) throw unusable_motion(join(field, "bvh"), join(field, "bvh") + ": " + clip.message());
  MotionInput motion{std::move(clip).value(), {}};
  if (value.contains("joint_map")) {
    const nlohmann::json& map = value.at("joint_map");
    const std::string map_field = join(field, "joint_map");
    if (!map.is_object()) throw bad_field(map_field, "'" + map_field + "' must map model joint names to the rig's");
    std::map<std::string, std::string> names;
    for (const auto& [model, user] : map.items()) {
      if (!user.is_string()) throw bad_field(join(map_field, model), "joint names must be strings");
      names[model] = user.get<std::string>();
    }
    motion.names = JointNameMap(names);
  }
  return motion;
}

nlohmann::json write_motion(const Clip& clip) { return {{"bvh", format_bvh(clip)}}; }

nlohmann::json contacts_json(const ContactLabels& contacts) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& c : contacts) out.push_back({c[0], c[1]});
  return out;
}

nlohmann::json stylized_json(const StylizedMotion& motion) {
  return {{"motion", write_motion(motion.clip)},
          {"contacts", contacts_json(motion.contacts)},
          {"frames", motion.clip.frames},
          {"fps", motion.clip.fps()}};
}

}  // namespace motionstyle::server
