#include "server/api_error.h"

namespace motionstyle::server {
namespace {

struct KindInfo {
  int status;
  const char* code;
};

KindInfo info(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kBadRequest: return {400, "bad_request"};
    case ErrorKind::kInvalidJson: return {400, "invalid_json"};
    case ErrorKind::kInvalidField: return {400, "invalid_field"};
    case ErrorKind::kInvalidHeader: return {400, "invalid_header"};
    case ErrorKind::kInvalidQuery: return {400, "invalid_query"};
    case ErrorKind::kUnauthorised: return {401, "unauthorised"};
    case ErrorKind::kForbiddenOrigin: return {403, "origin_not_allowed"};
    case ErrorKind::kNotFound: return {404, "not_found"};
    case ErrorKind::kMethodNotAllowed: return {405, "method_not_allowed"};
    case ErrorKind::kRequestTimeout: return {408, "request_timeout"};
    case ErrorKind::kTooLarge: return {413, "too_large"};
    case ErrorKind::kUnsupportedMedia: return {415, "unsupported_media_type"};
    case ErrorKind::kUnusableMotion: return {422, "unusable_motion"};
    case ErrorKind::kUnknownStyle: return {422, "unknown_style"};
    case ErrorKind::kHeadersTooLarge: return {431, "headers_too_large"};
    case ErrorKind::kClientClosed: return {499, "client_closed_request"};
    case ErrorKind::kInternal: return {500, "internal"};
    case ErrorKind::kNotImplemented: return {501, "not_implemented"};
    case ErrorKind::kOverloaded: return {503, "overloaded"};
    case ErrorKind::kNotReady: return {503, "not_ready"};
    case ErrorKind::kDeadlineExceeded: return {504, "deadline_exceeded"};
    case ErrorKind::kHttpVersion: return {505, "http_version"};
  }
  return {500, "internal"};
}

}  // namespace

int http_status(ErrorKind kind) { return info(kind).status; }
const char* error_code(ErrorKind kind) { return info(kind).code; }

ErrorKind kind_of(ErrorCode code) {
  switch (code) {
    case ErrorCode::kUnusableMotion: return ErrorKind::kUnusableMotion;
    case ErrorCode::kInvalidArgument: return ErrorKind::kInvalidField;
    case ErrorCode::kUnknownStyle: return ErrorKind::kUnknownStyle;
    case ErrorCode::kInternal: return ErrorKind::kInternal;
  }
  return ErrorKind::kInternal;
}

}  // namespace motionstyle::server
