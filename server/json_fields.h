// Reading request bodies strictly: unknown fields, wrong types and out-of-range numbers are
// errors that name the field (400), so a typo never silently falls back to a default.
#pragma once

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <string>

#include "server/api_error.h"

namespace motionstyle::server {

// The body as a JSON object, or 400 invalid_json.
nlohmann::json parse_body(const std::string& body);

// Throws 400 when `object` (at `path`) is not an object or has a key outside `allowed`.
void require_fields(const nlohmann::json& object, const std::string& path, std::initializer_list<const char*> allowed);

// A number in [min, max], or `fallback` when the key is absent.
double number_field(const nlohmann::json& object, const std::string& path, const char* key, double fallback,
                    double min, double max);
int integer_field(const nlohmann::json& object, const std::string& path, const char* key, int fallback, int min,
                  int max);

// "a.b" for nested fields; "a" when `path` is empty.
std::string join(const std::string& path, const std::string& key);

}  // namespace motionstyle::server
