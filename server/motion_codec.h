// Motions in request and response bodies, in one of two forms (proto/motion.schema.json):
//   {"bvh": "<BVH text>"}                          what every animation tool exports;
//   {"skeleton": [...], "frame_time": s, "frames": [[...], ...]}   the same data as JSON arrays,
//     for web tools that hold poses in memory, at full double precision.
// Either may carry "joint_map" renaming the model's joints onto the rig's. An answer's motion
// takes the form its request's motion came in.
#pragma once

#include <nlohmann/json.hpp>

#include "core/stylize/stylizer.h"

namespace motionstyle::server {

enum class MotionForm { kBvh, kArrays };

// Throws 400 for a malformed Motion object, 422 (with the BVH's line, or the JSON field) for
// an unusable clip. `form`, when given, receives the form it came in.
MotionInput read_motion(const nlohmann::json& value, const std::string& field, MotionForm* form = nullptr);

nlohmann::json write_motion(const Clip& clip, MotionForm form = MotionForm::kBvh);
nlohmann::json contacts_json(const ContactLabels& contacts);
// The response body of a single result: motion, contacts, frames, fps.
nlohmann::json stylized_json(const StylizedMotion& motion, MotionForm form = MotionForm::kBvh);

}  // namespace motionstyle::server
