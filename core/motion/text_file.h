// Whole text files: read into a string, and written so that a killed process never leaves a
// half-written file under the final name (the text goes to a hidden temporary file beside it,
// which is then renamed over it).
#pragma once

#include <string>

#include "core/motion/status.h"

namespace motionstyle {

// The whole file, or "cannot open PATH".
Result<std::string> read_text_file(const std::string& path);

// On failure the final path is untouched. `create_folders`: make the missing parent folders
// first (a batch's output tree), rather than fail.
Status write_file_atomically(const std::string& path, const std::string& text, bool create_folders = false);

// True for the temporary files write_file_atomically() leaves behind when it is killed.
bool is_partial_output(const std::string& file_name);

}  // namespace motionstyle
