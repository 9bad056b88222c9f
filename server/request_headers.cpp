#include "server/request_headers.h"

#include <algorithm>
#include <cctype>

namespace motionstyle::server {

bool usable_request_id(const std::string& id) {
  return !id.empty() && id.size() <= 128 && std::all_of(id.begin(), id.end(), [](char c) { return c > 0x20 && c < 0x7f; });
}

int request_timeout_ms(const std::string& header, int server_default_ms) {
  if (header.empty()) return server_default_ms;
  // Digits only (strtol would take spaces, signs and overflow quietly).
  if (header.size() > 9 || !std::all_of(header.begin(), header.end(), [](unsigned char c) { return std::isdigit(c); }) ||
      std::stol(header) <= 0) {
    throw ApiError(ErrorKind::kInvalidHeader, "X-Request-Timeout-Ms must be a positive whole number of milliseconds",
                   "X-Request-Timeout-Ms");
  }
  return static_cast<int>(std::min<long>(std::stol(header), server_default_ms));
}

}  // namespace motionstyle::server
