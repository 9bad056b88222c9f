// The errors the API answers with: one enum of kinds, one table giving each its HTTP status
// and stable code, and the request field it is about. Body: {"error": {"code", "message",
// "field"?}}. Engine failures (a Status) map onto kinds by their ErrorCode, never by reading
// their message.
#pragma once

#include <stdexcept>
#include <string>

#include "core/motion/status.h"

namespace motionstyle::server {

enum class ErrorKind {
  kBadRequest,          // 400 bad_request: not HTTP as we read it.
  kInvalidJson,         // 400 invalid_json
  kInvalidField,        // 400 invalid_field: a body field or query parameter, named.
  kInvalidHeader,       // 400 invalid_header
  kInvalidQuery,        // 400 invalid_query: a malformed query string.
  kUnauthorised,        // 401 unauthorised
  kForbiddenOrigin,     // 403 origin_not_allowed: a browser page on an origin --cors-origins does not list.
  kNotFound,            // 404 not_found
  kMethodNotAllowed,    // 405 method_not_allowed (with Allow)
  kRequestTimeout,      // 408 request_timeout: headers or body too slow.
  kTooLarge,            // 413 too_large
  kUnsupportedMedia,    // 415 unsupported_media_type
  kUnusableMotion,      // 422 unusable_motion
  kUnknownStyle,        // 422 unknown_style
  kHeadersTooLarge,     // 431 headers_too_large
  kClientClosed,        // 499 client_closed_request (logged and counted only: nobody reads it)
  kInternal,            // 500 internal
  kNotImplemented,      // 501 not_implemented
  kOverloaded,          // 503 overloaded (with Retry-After)
  kNotReady,            // 503 not_ready
  kDeadlineExceeded,    // 504 deadline_exceeded
  kHttpVersion,         // 505 http_version
};

int http_status(ErrorKind kind);
const char* error_code(ErrorKind kind);
// The kind an engine failure is answered as.
ErrorKind kind_of(ErrorCode code);

struct ApiError : std::runtime_error {
  ApiError(ErrorKind kind, const std::string& message, std::string field = "")
      : std::runtime_error(message), kind(kind), field(std::move(field)) {}
  int status() const { return http_status(kind); }
  ErrorKind kind;
  std::string field;
};

inline ApiError bad_field(const std::string& field, const std::string& message) {
  return ApiError(ErrorKind::kInvalidField, message, field);
}
inline ApiError unusable_motion(const std::string& field, const std::string& message) {
  return ApiError(ErrorKind::kUnusableMotion, message, field);
}
// An engine failure as the API answers it.
inline ApiError engine_error(const Status& status) {
  return ApiError(kind_of(status.code()), status.message(), status.field());
}

}  // namespace motionstyle::server
