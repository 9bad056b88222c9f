// A bundled style's fitted code (motionstyle-train style_code): NAME.code.json beside the style
// clip NAME.bvh gives the transfer network's style code for a style it never learnt, in place
// of the code it reads off the clip.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/motion/status.h"

namespace motionstyle {

// The code in the file beside `clip_path` (its extension replaced by .code.json); nullopt when
// there is none. An unreadable file, or one without a "code" array of `dimension` finite
// numbers, is an error naming the file.
Result<std::optional<std::vector<float>>> read_style_code(const std::string& clip_path, int64_t dimension);

}  // namespace motionstyle
