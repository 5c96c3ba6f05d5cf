#include "common/json_fields.h"

#include <charconv>
#include <fstream>
#include <sstream>

namespace locobench {

std::string FormatNumber(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

nlohmann::json ParseJson(const std::string& text, const std::string& source) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {
    throw InputError(source, "", std::string("not valid JSON: ") + error.what());
  }
}

nlohmann::json ReadJsonFile(const std::string& path, const std::string& what) {
  std::ifstream file(path);
  if (!file) throw InputError(path, "", "cannot open " + what);
  std::ostringstream text;
  text << file.rdbuf();
  return ParseJson(text.str(), path);
}

std::string IndexedPath(const std::string& path, size_t index) { return path + "[" + std::to_string(index) + "]"; }

JsonFields::JsonFields(const nlohmann::json& object, std::string file, std::string path)
    : object_(object), file_(std::move(file)), path_(std::move(path)) {
  if (!object_.is_object()) Fail("", "must be an object");
}

JsonFields::JsonFields(const nlohmann::json& object, std::string file, std::string path,
                       const std::set<std::string>& known)
    : JsonFields(object, std::move(file), std::move(path)) {
  for (const auto& [key, value] : object_.items()) {
    if (!known.count(key)) Fail(key, "unknown field");
  }
}

double JsonFields::Number(const std::string& key, double fallback, double lo, double hi) const {
  const double value = Get<double>(key, fallback);
  if (!(value >= lo && value <= hi)) {
    Fail(key, "must be in [" + FormatNumber(lo) + ", " + FormatNumber(hi) + "], got " + FormatNumber(value));
  }
  return value;
}

void JsonFields::Fail(const std::string& key, const std::string& message) const {
  throw InputError(file_, key.empty() ? path_ : Path(key), message);
}

}  // namespace locobench
