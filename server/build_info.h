// What this server binary is: its version, the git revision it was configured from, and the
// API contract it serves (openapi.yaml, embedded at build time so it always matches).
#pragma once

#include <string>

namespace motionstyle::server {

const char* build_version();
const char* build_revision();
const std::string& openapi_text();

}  // namespace motionstyle::server
