// Reading a user's joint-name mapping (model joint name -> their rig's name) from JSON.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "core/motion/skeleton.h"

namespace motionstyle {

// The file holds one JSON object, e.g. {"Hips": "mixamorig:Hips", "Foot_L": "mixamorig:LeftFoot"}.
Result<JointNameMap> read_joint_map(const std::string& path);
// The same file, checked the same way, as the JSON object a request body carries; null when
// `path` is empty (no map).
Result<nlohmann::json> read_joint_map_json(const std::string& path);

}  // namespace motionstyle
