// Status and Result: how the motion core reports failure without exceptions.
#pragma once

#include <optional>
#include <string>
#include <utility>

namespace motionstyle {

// What kind of failure a Status reports, so that callers (the HTTP layer's status codes, the
// client's exit codes) never have to read it out of the message.
enum class ErrorCode {
  kUnusableMotion,   // The input data cannot be used: a bad file, missing joints, too short.
  kInvalidArgument,  // An option is out of its range or malformed.
  kUnknownStyle,     // A style name that the model does not have.
  kInternal,         // Our fault, not the caller's.
};

// The outcome of an operation: ok, or a human-readable reason it failed, its kind and, when it
// is about one input, that input's name ("content", "speed_scale", "footsteps[2]").
class Status {
 public:
  static Status Ok() { return Status(); }
  static Status Error(std::string message) { return Status(ErrorCode::kUnusableMotion, "", std::move(message)); }
  static Status Error(ErrorCode code, std::string field, std::string message) {
    return Status(code, std::move(field), std::move(message));
  }

  bool ok() const { return !message_.has_value(); }
  // The reason for the failure; empty when ok().
  const std::string& message() const {
    static const std::string kEmpty;
    return message_ ? *message_ : kEmpty;
  }
  ErrorCode code() const { return code_; }
  const std::string& field() const { return field_; }
  // The same failure about input `field`, its message prefixed "field: ".
  Status about(const std::string& field) const {
    return ok() ? *this : Status(code_, field_.empty() ? field : field + "." + field_, field + ": " + *message_);
  }

 private:
  Status() = default;
  Status(ErrorCode code, std::string field, std::string message)
      : message_(std::move(message)), code_(code), field_(std::move(field)) {}
  std::optional<std::string> message_;
  ErrorCode code_ = ErrorCode::kUnusableMotion;
  std::string field_;
};

// A value, or the Status that explains why there is none.
template <typename T>
class Result {
 public:
  Result(T value) : value_(std::move(value)), status_(Status::Ok()) {}  // NOLINT: implicit by design
  Result(Status error) : status_(std::move(error)) {}                   // NOLINT: implicit by design

  bool ok() const { return status_.ok(); }
  const Status& status() const { return status_; }
  const std::string& message() const { return status_.message(); }

  // Only valid when ok().
  const T& value() const& { return *value_; }
  T& value() & { return *value_; }
  T&& value() && { return std::move(*value_); }

 private:
  std::optional<T> value_;
  Status status_;
};

}  // namespace motionstyle
