// `motionstyle transfer | interpolate | edit-contacts | project | metrics | styles`: one call each,
// reading and writing BVH files, either on a motionstyle-server (`--server URL[,URL...]`, or
// MOTIONSTYLE_SERVER) or in-process on a model directory (`--local`).
#pragma once

#include <string>
#include <vector>

namespace motionstyle {

// Each returns the process exit code: 0 done, 1 the engine or the server refused (its message
// on stderr), 2 bad arguments.
int run_transfer(const std::vector<std::string>& args);
int run_interpolate(const std::vector<std::string>& args);
int run_edit_contacts(const std::vector<std::string>& args);
int run_project(const std::vector<std::string>& args);
int run_metrics(const std::vector<std::string>& args);
int run_styles(const std::vector<std::string>& args);

}  // namespace motionstyle
