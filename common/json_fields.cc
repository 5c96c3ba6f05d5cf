#include "common/json_fields.h"

#include "common/input_file.h"

#include <charconv>
#include <cmath>
#include <optional>
#include <set>

namespace locobench {

std::string FormatNumber(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

namespace {

// Follows the field path while nlohmann's parser reads, so that a parse error (1e400, which no double holds, or a
// syntax error) names the field it is in, as every other error does. It also stops at a key that an object repeats:
// nlohmann keeps the last one, so a repeated key would silently replace what a reader of the file sees first.
class FieldPathTracker : public nlohmann::json::json_sax_t {
 public:
  bool null() override { return Value(); }
  bool boolean(bool) override { return Value(); }
  bool number_integer(std::int64_t) override { return Value(); }
  bool number_unsigned(std::uint64_t) override { return Value(); }
  bool number_float(double, const std::string&) override { return Value(); }
  bool string(std::string&) override { return Value(); }
  bool binary(nlohmann::json::binary_t&) override { return Value(); }
  bool start_object(std::size_t) override { return Push(false); }
  bool key(std::string& key) override {
    levels_.back().key = key;
    if (!levels_.back().keys.insert(key).second) {
      repeated_key_ = key;
      return false;
    }
    return true;
  }
  bool end_object() override { return Pop(); }
  bool start_array(std::size_t) override { return Push(true); }
  bool end_array() override { return Pop(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

  // The field the parser was in: "terrains[2].difficulty".
  std::string Path() const {
    std::string path;
    for (const Level& level : levels_) path = level.array ? IndexedPath(path, level.index) : FieldPath(path, level.key);
    return path;
  }
  // The key an object repeats (none when no object does, or parsing stopped before one did).
  const std::optional<std::string>& repeated_key() const { return repeated_key_; }

 private:
  struct Level {
    bool array;
    std::size_t index = 0;
    std::string key;
    std::set<std::string> keys;  // of an object, so far
  };
  bool Value() {
    if (!levels_.empty() && levels_.back().array) ++levels_.back().index;
    return true;
  }
  bool Push(bool array) {
    levels_.push_back(Level{array, 0, {}});
    return true;
  }
  bool Pop() {
    levels_.pop_back();
    return Value();
  }
  std::vector<Level> levels_;
  std::optional<std::string> repeated_key_;
};

}  // namespace

nlohmann::json ParseJson(const std::string& text, const std::string& source) {
  nlohmann::json parsed;
  try {
    parsed = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& error) {
    FieldPathTracker tracker;
    nlohmann::json::sax_parse(text, &tracker);  // stops at the same error
    throw InputError(source, tracker.Path(), std::string("not valid JSON: ") + error.what());
  }
  FieldPathTracker tracker;
  nlohmann::json::sax_parse(text, &tracker);
  if (tracker.repeated_key()) {
    throw InputError(source, tracker.Path(),
                     "repeats the key \"" + *tracker.repeated_key() +
                         "\" in one object (JSON readers disagree on which one counts: give each key once)");
  }
  return parsed;
}

nlohmann::json ReadJsonFile(const std::string& path, const std::string& what) {
  return ParseJson(ReadInputFile(path, what), path);
}

std::string IndexedPath(const std::string& path, size_t index) { return path + "[" + std::to_string(index) + "]"; }
std::string FieldPath(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

std::string Range::Describe() const {
  if (std::isinf(lo) && std::isinf(hi)) return "a finite number";
  if (std::isinf(hi)) return "at least " + FormatNumber(lo);
  if (std::isinf(lo)) return "at most " + FormatNumber(hi);
  return "in [" + FormatNumber(lo) + ", " + FormatNumber(hi) + "]";
}

std::string UnknownFieldMessage(const std::set<std::string>& known) {
  std::string list;
  for (const std::string& key : known) list += (list.empty() ? "" : ", ") + key;
  return "unknown field (known: " + list + ")";
}

// ---- JsonValue ----

void JsonValue::Fail(const std::string& message) const { throw InputError(file_, path_, message); }

namespace {
std::string TypeOf(const nlohmann::json& v) { return v.type_name(); }
}  // namespace

std::string JsonValue::String() const {
  if (!value_->is_string()) Fail("must be a string, got " + TypeOf(*value_));
  return value_->get<std::string>();
}

bool JsonValue::Bool() const {
  if (!value_->is_boolean()) Fail("must be true or false, got " + TypeOf(*value_));
  return value_->get<bool>();
}

double JsonValue::Number(Range range) const {
  if (!value_->is_number()) Fail("must be a number, got " + TypeOf(*value_));
  const double value = value_->get<double>();
  if (!std::isfinite(value) || !range.Contains(value))
    Fail("must be " + range.Describe() + ", got " + FormatNumber(value));
  return value;
}

std::int64_t JsonValue::Integer(Range range) const {
  if (value_->is_number_integer()) {
    const auto value = value_->get<std::int64_t>();
    if (value_->is_number_unsigned() && value_->get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX)) {
      Fail("is too large");
    }
    if (!range.Contains(static_cast<double>(value))) {
      Fail("must be an integer " + range.Describe() + ", got " + std::to_string(value));
    }
    return value;
  }
  const double value = Number();
  if (value != std::floor(value) || std::abs(value) > 9.007199254740992e15)
    Fail("must be an integer, got " + FormatNumber(value));
  if (!range.Contains(value)) Fail("must be an integer " + range.Describe() + ", got " + FormatNumber(value));
  return static_cast<std::int64_t>(value);
}

std::uint64_t JsonValue::Unsigned() const {
  if (value_->is_number_unsigned()) return value_->get<std::uint64_t>();
  if (value_->is_number_integer() && value_->get<std::int64_t>() >= 0) return value_->get<std::uint64_t>();
  Fail("must be a non-negative integer, got " + value_->dump());
}

std::optional<double> JsonValue::NumberOrNull() const {
  if (value_->is_null()) return std::nullopt;
  if (!value_->is_number()) Fail("must be a number or null, got " + TypeOf(*value_));
  return value_->get<double>();
}

size_t JsonValue::ArraySize(size_t size) const {
  if (!value_->is_array()) Fail("must be an array, got " + TypeOf(*value_));
  if (size > 0 && value_->size() != size) {
    Fail("must have " + std::to_string(size) + " elements, got " + std::to_string(value_->size()));
  }
  return value_->size();
}

JsonValue JsonValue::Element(size_t index) const {
  ArraySize();
  return JsonValue((*value_)[index], file_, IndexedPath(path_, index));
}

std::vector<double> JsonValue::Numbers(size_t size, Range range) const {
  std::vector<double> out(ArraySize(size));
  for (size_t i = 0; i < out.size(); ++i) out[i] = Element(i).Number(range);
  return out;
}

std::vector<std::string> JsonValue::Strings() const {
  std::vector<std::string> out(ArraySize());
  for (size_t i = 0; i < out.size(); ++i) out[i] = Element(i).String();
  return out;
}

// ---- JsonFields ----

JsonFields::JsonFields(const nlohmann::json& object, std::string file, std::string path)
    : object_(&object), file_(std::move(file)), path_(std::move(path)) {
  if (!object_->is_object()) Fail("", "must be an object, got " + TypeOf(*object_));
}

JsonFields::JsonFields(const nlohmann::json& object, std::string file, std::string path,
                       const std::set<std::string>& known)
    : JsonFields(object, std::move(file), std::move(path)) {
  for (const auto& [key, value] : object_->items()) {
    if (!known.count(key) && key != "comment") Fail(key, UnknownFieldMessage(known));
  }
}

JsonValue JsonFields::Required(const std::string& key) const {
  if (!Has(key)) Fail(key, "is required");
  return JsonValue(object_->at(key), file_, Path(key));
}

std::optional<JsonValue> JsonFields::Optional(const std::string& key) const {
  if (!Has(key)) return std::nullopt;
  return JsonValue(object_->at(key), file_, Path(key));
}

double JsonFields::Number(const std::string& key, double fallback, double lo, double hi) const {
  if (!Has(key)) return fallback;
  return Required(key).Number(Range{lo, hi});
}

std::int64_t JsonFields::Integer(const std::string& key, std::int64_t fallback, double lo, double hi) const {
  if (!Has(key)) return fallback;
  return Required(key).Integer(Range{lo, hi});
}

void JsonFields::Fail(const std::string& key, const std::string& message) const {
  throw InputError(file_, key.empty() ? path_ : Path(key), message);
}

// ---- JsonReader / JsonWriter ----

JsonReader::JsonReader(const nlohmann::json& object, std::string file, std::string path)
    : object_(&object), file_(std::move(file)), path_(std::move(path)) {
  if (!object_->is_object()) throw InputError(file_, path_, "must be an object, got " + TypeOf(*object_));
}

std::optional<JsonValue> JsonReader::Take(const char* key) {
  visited_.insert(key);
  const auto it = object_->find(key);
  if (it == object_->end()) return std::nullopt;
  return JsonValue(*it, file_, FieldPath(path_, key));
}

void JsonReader::Visit(const char* key, double* value, Range range) {
  if (const auto v = Take(key)) *value = v->Number(range);
}

void JsonReader::Visit(const char* key, int* value, Range range) {
  const Range bounded{std::max(range.lo, static_cast<double>(INT32_MIN)),
                      std::min(range.hi, static_cast<double>(INT32_MAX))};
  if (const auto v = Take(key)) *value = static_cast<int>(v->Integer(bounded));
}

void JsonReader::Visit(const char* key, bool* value) {
  if (const auto v = Take(key)) *value = v->Bool();
}

void JsonReader::Visit(const char* key, std::string* value) {
  if (const auto v = Take(key)) *value = v->String();
}

void JsonReader::VisitInterval(const char* key, double* min, double* max, Range range) {
  if (const auto v = Take(key)) {
    const std::vector<double> pair = v->Numbers(2, range);
    if (!(pair[0] <= pair[1])) v->Fail("must be [min, max] with min ≤ max");
    *min = pair[0];
    *max = pair[1];
  }
}

void JsonReader::Finish() const {
  for (const auto& [key, value] : object_->items()) {
    if (!visited_.count(key) && key != "comment") Fail(key, UnknownFieldMessage(visited_));
  }
}

void JsonReader::Fail(const std::string& key, const std::string& message) const {
  throw InputError(file_, key.empty() ? path_ : FieldPath(path_, key), message);
}

void JsonWriter::Fail(const std::string& key, const std::string& message) const {
  ThrowInternalError("JsonWriter", __FILE__, __LINE__, key + ": " + message);
}

}  // namespace locobench
