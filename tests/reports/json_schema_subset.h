// A validator for the subset of JSON Schema (draft 2020-12) that docs/results-schema.json uses, so the schema test
// runs with no Python or third-party C++ validator installed. Supported: type, properties, required,
// additionalProperties, propertyNames, items, enum, const, minimum, maximum, minLength, pattern, and $ref to
// "#/$defs/NAME". Any other keyword is reported as an error, so the schema cannot silently outgrow the validator.
// When python3 with the jsonschema module is present the test also validates with it (a full implementation).
#pragma once

#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace locobench::reports::testing {

class SchemaSubsetValidator {
 public:
  explicit SchemaSubsetValidator(nlohmann::json root) : root_(std::move(root)) {}

  // Errors as "path: what"; empty when the instance is valid.
  std::vector<std::string> Validate(const nlohmann::json& instance) {
    errors_.clear();
    Check(root_, instance, "$");
    return errors_;
  }

 private:
  void Fail(const std::string& path, const std::string& what) { errors_.push_back(path + ": " + what); }

  static bool IsType(const nlohmann::json& v, const std::string& type) {
    if (type == "null") return v.is_null();
    if (type == "boolean") return v.is_boolean();
    if (type == "object") return v.is_object();
    if (type == "array") return v.is_array();
    if (type == "string") return v.is_string();
    if (type == "number") return v.is_number();
    if (type == "integer") {
      return v.is_number_integer() || (v.is_number_float() && v.get<double>() == static_cast<double>(static_cast<long long>(v.get<double>())));
    }
    return false;
  }

  void Check(const nlohmann::json& schema, const nlohmann::json& v, const std::string& path) {
    static const std::set<std::string> kKnown{
        "$schema", "$id",   "title", "description", "$defs",   "type",    "properties", "required",  "additionalProperties",
        "propertyNames", "items", "enum", "const", "minimum", "maximum", "minLength", "pattern", "$ref"};
    if (schema.is_boolean()) {
      if (!schema.get<bool>()) Fail(path, "not allowed (schema false)");
      return;
    }
    for (const auto& [key, value] : schema.items()) {
      if (!kKnown.count(key)) Fail(path, "schema keyword \"" + key + "\" not supported by the subset validator");
    }
    if (schema.contains("$ref")) {
      const std::string ref = schema["$ref"];
      const std::string prefix = "#/$defs/";
      if (ref.rfind(prefix, 0) != 0 || !root_["$defs"].contains(ref.substr(prefix.size()))) {
        Fail(path, "unresolvable $ref " + ref);
      } else {
        Check(root_["$defs"][ref.substr(prefix.size())], v, path);
      }
    }
    if (schema.contains("type")) {
      std::vector<std::string> types;
      if (schema["type"].is_string()) types.push_back(schema["type"]);
      else for (const auto& t : schema["type"]) types.push_back(t);
      bool ok = false;
      for (const std::string& t : types) ok = ok || IsType(v, t);
      if (!ok) {
        Fail(path, "has type " + std::string(v.type_name()) + ", schema wants " + schema["type"].dump());
        return;
      }
    }
    if (schema.contains("const") && v != schema["const"]) Fail(path, "must equal " + schema["const"].dump());
    if (schema.contains("enum")) {
      bool found = false;
      for (const auto& e : schema["enum"]) found = found || (e == v);
      if (!found) Fail(path, v.dump() + " not in " + schema["enum"].dump());
    }
    if (v.is_number()) {
      if (schema.contains("minimum") && v.get<double>() < schema["minimum"].get<double>()) Fail(path, "below minimum");
      if (schema.contains("maximum") && v.get<double>() > schema["maximum"].get<double>()) Fail(path, "above maximum");
    }
    if (v.is_string()) {
      const std::string s = v;
      if (schema.contains("minLength") && s.size() < schema["minLength"].get<size_t>()) Fail(path, "too short");
      if (schema.contains("pattern") && !std::regex_search(s, std::regex(schema["pattern"].get<std::string>()))) {
        Fail(path, "\"" + s + "\" does not match " + schema["pattern"].get<std::string>());
      }
    }
    if (v.is_object()) {
      if (schema.contains("required")) {
        for (const auto& r : schema["required"]) {
          if (!v.contains(r.get<std::string>())) Fail(path, "missing required " + r.get<std::string>());
        }
      }
      const nlohmann::json props = schema.value("properties", nlohmann::json::object());
      for (const auto& [key, value] : v.items()) {
        const std::string p = path + "." + key;
        if (schema.contains("propertyNames")) Check(schema["propertyNames"], key, p + " (name)");
        if (props.contains(key)) {
          Check(props[key], value, p);
        } else if (schema.contains("additionalProperties")) {
          Check(schema["additionalProperties"], value, p);
        }
      }
    }
    if (v.is_array() && schema.contains("items")) {
      for (size_t i = 0; i < v.size(); ++i) Check(schema["items"], v[i], path + "[" + std::to_string(i) + "]");
    }
  }

  nlohmann::json root_;
  std::vector<std::string> errors_;
};

}  // namespace locobench::reports::testing
