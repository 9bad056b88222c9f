// The motion-quality figures of one clip (POST /metrics, `motionstyle metrics`): contacts
// against a reference's or against those its own hip velocity implies, foot skating, the
// trajectory against a reference, and the style classifier's verdict.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <optional>
#include <string>

#include "core/stylize/stylizer.h"

namespace motionstyle {

// The report as the JSON object of POST /metrics' response. `expected_style`, when not empty,
// adds whether the classifier agrees with it. A reference must have as many frames as the motion.
Result<nlohmann::json> quality_report(const Stylizer& stylizer, const MotionInput& motion,
                                      const std::optional<MotionInput>& reference, const std::string& expected_style);

}  // namespace motionstyle
