// Reading JSON input files (suites, robot.json, tuning files) with the file and the field path in every error, e.g.
// "suites/x.json: terrains[1].difficulties: must be in [0, 1], got 1.5", and with unknown keys rejected where the
// reader lists the known ones: a misspelt key would otherwise silently take its default.
#pragma once

#include <nlohmann/json.hpp>

#include <set>
#include <string>

#include "common/error.h"

namespace locobench {

// The shortest decimal that reads back as the same double ("0.3", "1e-05"): numbers in messages and file names.
std::string FormatNumber(double value);

// JSON text parsed, or an InputError "source: not valid JSON: ..." naming where the parser stopped.
nlohmann::json ParseJson(const std::string& text, const std::string& source);
// The JSON file at `path`; InputError "path: cannot open `what`" or as ParseJson.
nlohmann::json ReadJsonFile(const std::string& path, const std::string& what = "the file");

// "path[i]"
std::string IndexedPath(const std::string& path, size_t index);

// One JSON object of an input file. `path` is the object's own field path ("" at the top level).
class JsonFields {
 public:
  // Any keys allowed.
  JsonFields(const nlohmann::json& object, std::string file, std::string path);
  // Only `known` keys allowed; any other is an InputError naming it.
  JsonFields(const nlohmann::json& object, std::string file, std::string path, const std::set<std::string>& known);

  bool Has(const std::string& key) const { return object_.contains(key); }
  const nlohmann::json& At(const std::string& key) const { return object_.at(key); }
  const nlohmann::json& object() const { return object_; }
  std::string Path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& file() const { return file_; }

  // The value of `key` as T, `fallback` when absent; the wrong JSON type is an InputError naming the field.
  template <typename T>
  T Get(const std::string& key, T fallback) const {
    if (!Has(key)) return fallback;
    try {
      return object_.at(key).get<T>();
    } catch (const nlohmann::json::exception&) {
      Fail(key, std::string("has the wrong type (") + object_.at(key).type_name() + ")");
    }
  }
  // A number in [lo, hi] (NaN never is).
  double Number(const std::string& key, double fallback, double lo, double hi) const;

  // InputError at this object's `key` (at the object itself when key is empty).
  [[noreturn]] void Fail(const std::string& key, const std::string& message) const;

 private:
  const nlohmann::json& object_;
  std::string file_;
  std::string path_;
};

}  // namespace locobench
