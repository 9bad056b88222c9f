#include "client/joint_map.h"

#include <fstream>
#include <nlohmann/json.hpp>

namespace motionstyle {

Result<nlohmann::json> read_joint_map_json(const std::string& path) {
  if (path.empty()) return nlohmann::json(nullptr);
  std::ifstream file(path);
  if (!file) return Status::Error("cannot open joint map " + path);
  nlohmann::json json = nlohmann::json::parse(file, nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded() || !json.is_object()) {
    return Status::Error(path + ": a joint map is a JSON object of model name -> rig name");
  }
  for (const auto& [model_name, user_name] : json.items()) {
    if (!user_name.is_string()) {
      return Status::Error(path + ": the rig name for " + model_name + " is not a string");
    }
  }
  return json;
}

Result<JointNameMap> read_joint_map(const std::string& path) {
  if (path.empty()) return Status::Error("cannot open joint map (no path given)");
  auto json = read_joint_map_json(path);
  if (!json.ok()) return json.status();
  std::map<std::string, std::string> names;
  for (const auto& [model_name, user_name] : json.value().items()) names[model_name] = user_name.get<std::string>();
  return JointNameMap(std::move(names));
}

}  // namespace motionstyle
