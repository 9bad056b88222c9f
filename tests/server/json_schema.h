// Just enough JSON Schema to check proto/'s examples and the server's answers against proto/'s
// schemas: $ref to sibling files, type, required, properties, additionalProperties, items,
// minItems/maxItems, minimum/maximum, enum, oneOf; a type may be a list. Returns the first problem, or "".
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "server_process.h"

namespace motionstyle::testing {

inline std::string schema_problem(const nlohmann::json& value, const nlohmann::json& schema, const std::string& dir,
                                  const std::string& where = "$") {
  using nlohmann::json;
  if (schema.contains("$ref")) {
    return schema_problem(value, json::parse(read_text(dir + "/" + schema["$ref"].get<std::string>())), dir, where);
  }
  if (schema.contains("oneOf")) {
    int matches = 0;
    for (const json& option : schema["oneOf"]) matches += schema_problem(value, option, dir, where).empty();
    if (matches != 1) return where + ": matches " + std::to_string(matches) + " of oneOf";
  }
  if (schema.contains("enum")) {
    bool found = false;
    for (const json& e : schema["enum"]) found |= e == value;
    if (!found) return where + ": not one of the enum";
  }
  if (schema.contains("type")) {
    // One type name, or a list of them.
    const json types = schema["type"].is_array() ? schema["type"] : json::array({schema["type"]});
    bool ok = false;
    for (const json& t : types) {
      const std::string type = t;
      ok |= (type == "object" && value.is_object()) || (type == "array" && value.is_array()) ||
            (type == "string" && value.is_string()) || (type == "number" && value.is_number()) ||
            (type == "integer" && value.is_number_integer()) || (type == "boolean" && value.is_boolean()) ||
            (type == "null" && value.is_null());
    }
    if (!ok) return where + ": not of type " + types.dump();
  }
  if (value.is_number()) {
    if (schema.contains("minimum") && value.get<double>() < schema["minimum"].get<double>()) return where + ": below minimum";
    if (schema.contains("maximum") && value.get<double>() > schema["maximum"].get<double>()) return where + ": above maximum";
  }
  if (value.is_object()) {
    for (const json& key : schema.value("required", json::array())) {
      if (!value.contains(key.get<std::string>())) return where + ": lacks " + key.get<std::string>();
    }
    const json properties = schema.value("properties", json::object());
    for (const auto& [key, v] : value.items()) {
      if (properties.contains(key)) {
        if (auto p = schema_problem(v, properties[key], dir, where + "." + key); !p.empty()) return p;
      } else if (schema.contains("additionalProperties")) {
        const json& extra = schema["additionalProperties"];
        if (extra.is_boolean() && !extra.get<bool>()) return where + ": unexpected " + key;
        if (extra.is_object()) {
          if (auto p = schema_problem(v, extra, dir, where + "." + key); !p.empty()) return p;
        }
      }
    }
  }
  if (value.is_array()) {
    if (schema.contains("minItems") && value.size() < schema["minItems"].get<size_t>()) return where + ": too few items";
    if (schema.contains("maxItems") && value.size() > schema["maxItems"].get<size_t>()) return where + ": too many items";
    if (schema.contains("items")) {
      for (size_t i = 0; i < value.size(); ++i) {
        if (auto p = schema_problem(value[i], schema["items"], dir, where + "[" + std::to_string(i) + "]"); !p.empty()) return p;
      }
    }
  }
  return "";
}

}  // namespace motionstyle::testing
