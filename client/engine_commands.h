// `motionstyle transfer | interpolate | edit-contacts | project` run with --local: the engine
// in-process on a model directory (the bundled one by default), reading and writing BVH files.
#pragma once

#include <string>
#include <vector>

namespace motionstyle {

// Each returns the process exit code: 0 done, 1 the engine refused the input (message on
// stderr), 2 bad arguments.
int run_transfer(const std::vector<std::string>& args);
int run_interpolate(const std::vector<std::string>& args);
int run_edit_contacts(const std::vector<std::string>& args);
int run_project(const std::vector<std::string>& args);

}  // namespace motionstyle
