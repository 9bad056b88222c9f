#include "server/json_fields.h"

#include <cmath>
#include <sstream>

#include "core/motion/message_text.h"

namespace motionstyle::server {

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

nlohmann::json parse_body(const std::string& body) {
  nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
  if (j.is_discarded()) throw ApiError(ErrorKind::kInvalidJson, "the body is not valid JSON");
  if (!j.is_object()) throw ApiError(ErrorKind::kInvalidJson, "the body must be a JSON object");
  return j;
}

void require_fields(const nlohmann::json& object, const std::string& path, std::initializer_list<const char*> allowed) {
  if (!object.is_object()) throw bad_field(path, "'" + path + "' must be an object");
  for (const auto& [key, value] : object.items()) {
    bool known = false;
    for (const char* a : allowed) known = known || key == a;
    if (!known) {
      // The key is the client's: quote only its start, so the answer stays small.
      const std::string field = join(path, quoted_prefix(key));
      throw bad_field(field, "unknown field '" + field + "'");
    }
  }
}

double number_field(const nlohmann::json& object, const std::string& path, const char* key, double fallback,
                    double min, double max) {
  if (!object.contains(key)) return fallback;
  const nlohmann::json& v = object.at(key);
  const std::string field = join(path, key);
  if (!v.is_number()) throw bad_field(field, "'" + field + "' must be a number");
  const double x = v.get<double>();
  if (!std::isfinite(x) || x < min || x > max) {
    std::ostringstream m;
    m << "'" << field << "' must lie in [" << min << ", " << max << "]";
    throw bad_field(field, m.str());
  }
  return x;
}

int integer_field(const nlohmann::json& object, const std::string& path, const char* key, int fallback, int min,
                  int max) {
  if (!object.contains(key)) return fallback;
  const std::string field = join(path, key);
  if (!object.at(key).is_number_integer()) throw bad_field(field, "'" + field + "' must be an integer");
  return static_cast<int>(number_field(object, path, key, fallback, min, max));
}

}  // namespace motionstyle::server
