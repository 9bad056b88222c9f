#include "core/stylize/style_code_file.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace motionstyle {

Result<std::optional<std::vector<float>>> read_style_code(const std::string& clip_path, int64_t dimension) {
  const std::filesystem::path path = std::filesystem::path(clip_path).replace_extension(".code.json");
  std::ifstream in(path);
  if (!in) return std::optional<std::vector<float>>{};
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
  const std::string where = path.string() + ": ";
  if (j.is_discarded() || !j.is_object()) return Status::Error(where + "not a JSON object");
  if (!j.contains("code") || !j["code"].is_array()) return Status::Error(where + "no \"code\" array");
  if (static_cast<int64_t>(j["code"].size()) != dimension) {
    return Status::Error(where + "a code of " + std::to_string(j["code"].size()) +
                         " numbers, the transfer network's has " + std::to_string(dimension));
  }
  std::vector<float> code;
  for (const nlohmann::json& value : j["code"]) {
    if (!value.is_number() || !std::isfinite(value.get<double>())) {
      return Status::Error(where + "a code entry that is not a finite number");
    }
    code.push_back(value.get<float>());
  }
  return std::optional<std::vector<float>>(std::move(code));
}

}  // namespace motionstyle
