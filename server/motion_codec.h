// Motions in request and response bodies: {"bvh": "<BVH text>"} (what every animation tool
// exports), with an optional "joint_map" renaming the model's joints onto the rig's.
#pragma once

#include <nlohmann/json.hpp>

#include "core/stylize/stylizer.h"

namespace motionstyle::server {

// Throws 400 for a malformed Motion object, 422 (with the BVH's line) for an unusable clip.
MotionInput read_motion(const nlohmann::json& value, const std::string& field);

nlohmann::json write_motion(const Clip& clip);
nlohmann::json contacts_json(const ContactLabels& contacts);
// The response body of a single result: motion, contacts, frames, fps.
nlohmann::json stylized_json(const StylizedMotion& motion);

}  // namespace motionstyle::server
