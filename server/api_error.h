// An error the API answers with: HTTP status, a stable code, a message for people, and the
// request field it is about. Body: {"error": {"code", "message", "field"?}}.
#pragma once

#include <stdexcept>
#include <string>

namespace motionstyle::server {

struct ApiError : std::runtime_error {
  ApiError(int status, std::string code, const std::string& message, std::string field = "")
      : std::runtime_error(message), status(status), code(std::move(code)), field(std::move(field)) {}
  int status;
  std::string code;
  std::string field;
};

inline ApiError bad_field(const std::string& field, const std::string& message) {
  return ApiError(400, "invalid_field", message, field);
}
inline ApiError unusable_motion(const std::string& field, const std::string& message) {
  return ApiError(422, "unusable_motion", message, field);
}

}  // namespace motionstyle::server
