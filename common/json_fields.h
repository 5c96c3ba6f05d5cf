// Reading and writing the project's JSON files with one pattern and one set of words for what is wrong. Every error is
// an InputError "file: field.path: what is wrong" (the command line exits 2), for a missing field, a wrong type, a
// number out of range or an unknown key alike.
//
// Two kinds of files, two rules for keys nobody reads:
//  - files people write (suites, robot.json, policy.json, tuning files, terrain specs): unknown keys are errors, so a
//    misspelt key cannot silently take its default; "comment" is allowed in every object for free text;
//  - files locobench writes (results.json, the run journal): unknown keys are ignored, so that a newer writer's
//    additions do not break an older reader (design.md "File formats").
//
// Plain configuration structs use the archive pattern of Drake's Serialize(Archive*): one function per struct names
// each field once, with its range, and drives both reading (JsonReader) and writing (JsonWriter):
//
//   template <class Archive> void Serialize(Archive* a, WorldConfig* c) {
//     a->Visit("dt_s", &c->dt_s, Range{1e-4, 0.05});
//     a->Nested("body", &c->body);
//   }
//   WorldConfig config;  ReadJsonObject(json, "suite.json", "physics", &config);  json out = WriteJsonObject(config);
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/error.h"

namespace locobench {

// The shortest decimal that reads back as the same double ("0.3", "1e-05"): numbers in messages and file names.
std::string FormatNumber(double value);

// JSON text parsed, or an InputError "source: not valid JSON: ..." naming where the parser stopped (numbers too large
// for a double, such as 1e400, included).
nlohmann::json ParseJson(const std::string& text, const std::string& source);
// The JSON file at `path`; InputError "path: cannot open `what`" or as ParseJson.
nlohmann::json ReadJsonFile(const std::string& path, const std::string& what = "the file");

// "path[i]" and "path.key" ("key" at the top level).
std::string IndexedPath(const std::string& path, size_t index);
std::string FieldPath(const std::string& path, const std::string& key);

// Bounds of a number; NaN is never inside.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool Contains(double value) const { return value >= lo && value <= hi; }
  std::string Describe() const;  // "in [lo, hi]", "≥ lo", ...
};
inline constexpr Range kNonNegative{0.0, std::numeric_limits<double>::infinity()};

class JsonFields;

// One JSON value of an input file, with its field path, read with its type checked.
class JsonValue {
 public:
  JsonValue(const nlohmann::json& value, std::string file, std::string path)
      : value_(&value), file_(std::move(file)), path_(std::move(path)) {}

  const nlohmann::json& json() const { return *value_; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  bool IsNull() const { return value_->is_null(); }

  std::string String() const;
  bool Bool() const;
  double Number(Range range = {}) const;
  // An integral number (4 and 4.0 both) in range; a non-negative integer of up to 64 bits.
  std::int64_t Integer(Range range = {}) const;
  std::uint64_t Unsigned() const;
  // A number, or nullopt for null (results.json writes non-finite values as null).
  std::optional<double> NumberOrNull() const;
  // An array (any size, or exactly `size` elements when size > 0) and its elements.
  size_t ArraySize(size_t size = 0) const;
  JsonValue Element(size_t index) const;
  // Every element a number in range (exactly `size` of them when size > 0).
  std::vector<double> Numbers(size_t size = 0, Range range = {}) const;
  std::vector<std::string> Strings() const;

  [[noreturn]] void Fail(const std::string& message) const;

 private:
  const nlohmann::json* value_;
  std::string file_;
  std::string path_;
};

// One JSON object of a file. `path` is the object's own field path ("" at the top level).
class JsonFields {
 public:
  // A file locobench writes: any keys allowed.
  JsonFields(const nlohmann::json& object, std::string file, std::string path);
  // A file people write: only `known` keys (and "comment") allowed; any other is an InputError naming it.
  JsonFields(const nlohmann::json& object, std::string file, std::string path, const std::set<std::string>& known);

  bool Has(const std::string& key) const { return object_->contains(key); }
  const nlohmann::json& At(const std::string& key) const { return object_->at(key); }
  const nlohmann::json& object() const { return *object_; }
  std::string Path(const std::string& key) const { return FieldPath(path_, key); }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }

  // The value at `key`: Required fails when it is missing.
  JsonValue Required(const std::string& key) const;
  std::optional<JsonValue> Optional(const std::string& key) const;

  // The value of `key` as T, `fallback` when absent; the wrong JSON type is an InputError naming the field.
  template <typename T>
  T Get(const std::string& key, T fallback) const {
    if (!Has(key)) return fallback;
    try {
      return object_->at(key).get<T>();
    } catch (const nlohmann::json::exception&) {
      Fail(key, std::string("has the wrong type (") + object_->at(key).type_name() + ")");
    }
  }
  // A number in range (NaN never is), `fallback` when absent.
  double Number(const std::string& key, double fallback, double lo, double hi) const;
  // An integer in range (4 and 4.0, not 2.7), `fallback` when absent.
  std::int64_t Integer(const std::string& key, std::int64_t fallback, double lo, double hi) const;

  // InputError at this object's `key` (at the object itself when key is empty).
  [[noreturn]] void Fail(const std::string& key, const std::string& message) const;

 private:
  const nlohmann::json* object_;
  std::string file_;
  std::string path_;
};

// The one wording for an unknown key: "unknown field (known: a, b, c)".
std::string UnknownFieldMessage(const std::set<std::string>& known);

// ---- The archive pattern ----

// Reads the fields a Serialize function visits from a JSON object; absent fields keep their values.
class JsonReader {
 public:
  JsonReader(const nlohmann::json& object, std::string file, std::string path);

  static constexpr bool kReading = true;
  void Visit(const char* key, double* value, Range range = {});
  void Visit(const char* key, int* value, Range range = {});
  void Visit(const char* key, bool* value);
  void Visit(const char* key, std::string* value);
  template <size_t N>
  void Visit(const char* key, std::array<double, N>* value, Range range = {}) {
    if (const auto v = Take(key)) {
      const std::vector<double> numbers = v->Numbers(N, range);
      std::copy(numbers.begin(), numbers.end(), value->begin());
    }
  }
  // A [min, max] pair, both in range and min ≤ max.
  void VisitInterval(const char* key, double* min, double* max, Range range = {});
  template <typename S>
  void Nested(const char* key, S* sub) {
    if (const auto v = Take(key)) {
      JsonReader reader(v->json(), file_, v->path());
      Serialize(&reader, sub);
      reader.Finish();
    }
  }
  // An object that may be absent: present, it starts from S's defaults.
  template <typename S>
  void Nested(const char* key, std::optional<S>* sub) {
    if (Has(key)) {
      sub->emplace();
      Nested(key, &**sub);
    } else {
      visited_.insert(key);
    }
  }
  bool Has(const char* key) const { return object_->contains(key); }
  // Rejects the keys no Visit asked for (but "comment").
  void Finish() const;
  [[noreturn]] void Fail(const std::string& key, const std::string& message) const;
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }

 private:
  std::optional<JsonValue> Take(const char* key);

  const nlohmann::json* object_;
  std::string file_;
  std::string path_;
  std::set<std::string> visited_;
};

// Writes every visited field into a JSON object.
class JsonWriter {
 public:
  static constexpr bool kReading = false;
  template <typename T>
  void Visit(const char* key, T* value, Range = {}) {
    json_[key] = *value;
  }
  void VisitInterval(const char* key, double* min, double* max, Range = {}) { json_[key] = {*min, *max}; }
  template <typename S>
  void Nested(const char* key, S* sub) {
    JsonWriter writer;
    Serialize(&writer, sub);
    json_[key] = std::move(writer.json_);
  }
  template <typename S>
  void Nested(const char* key, std::optional<S>* sub) {
    if (sub->has_value()) Nested(key, &**sub);
  }
  [[noreturn]] void Fail(const std::string& key, const std::string& message) const;  // an internal error here
  nlohmann::json& json() { return json_; }

 private:
  nlohmann::json json_ = nlohmann::json::object();
};

// `*out`'s fields from `object` (those absent keep their values); InputError for anything wrong.
template <typename S>
void ReadJsonObject(const nlohmann::json& object, const std::string& file, const std::string& path, S* out) {
  JsonReader reader(object, file, path);
  Serialize(&reader, out);
  reader.Finish();
}

template <typename S>
nlohmann::json WriteJsonObject(S value) {
  JsonWriter writer;
  Serialize(&writer, &value);
  return std::move(writer.json());
}

}  // namespace locobench
