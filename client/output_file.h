// Writing outputs so that a killed process never leaves a half-written file under the final
// name: the text goes to a hidden temporary file beside it, which is then renamed over it.
#pragma once

#include <string>

#include "core/motion/status.h"

namespace motionstyle {

// Creates the parent folders; on failure the final path is untouched.
Status write_file_atomically(const std::string& path, const std::string& text);

// True for the temporary files write_file_atomically() leaves behind when it is killed.
bool is_partial_output(const std::string& file_name);

}  // namespace motionstyle
