#include "policies/builtin/builtin_policy.h"

#include <filesystem>
#include <set>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/json_fields.h"
#include "policies/builtin/stand_policy.h"
#include "policies/builtin/trot_params.h"
#include "policies/builtin/trot_policy.h"

namespace locobench::policies::builtin {
namespace {

std::string Bare(const std::string& name) { return name.rfind("builtin:", 0) == 0 ? name.substr(8) : name; }

// The fields of a tuning file (docs/trot.md "Tuning files").
const std::set<std::string> kTuningFileFields{"schema_version", "robot", "source", "stand", "trot"};

// The section of `params` for policy `key`: params[key] in the tuning-file format, else params itself (the policy's
// fields directly). A file-format object with anything else in it is an error, not silently ignored.
const nlohmann::json& Section(const nlohmann::json& params, const char* key, const nlohmann::json& empty,
                              const std::string& source) {
  if (params.is_null()) return empty;
  if (!params.is_object()) throw InputError(source, "params", "must be an object");
  const bool file_format = params.contains("stand") || params.contains("trot") || params.contains("schema_version") ||
                           params.contains("source");
  if (!file_format) return params;
  JsonFields(params, source, "", kTuningFileFields);  // rejects unknown keys
  auto it = params.find(key);
  return it == params.end() ? empty : *it;
}

}  // namespace

std::unique_ptr<Policy> MakeBuiltinPolicy(const std::string& name, const robots::RobotModel& model,
                                          const nlohmann::json& params, double gravity_mps2) {
  const std::string bare = Bare(name);
  const nlohmann::json empty = nlohmann::json::object();
  const std::string source = params.is_object() && params.contains("source") ? params["source"].get<std::string>() : "";
  if (bare == "stand") {
    StandParams p;
    FromJson(Section(params, "stand", empty, source), &p, source);
    return std::make_unique<StandPolicy>(model, p, gravity_mps2);
  }
  if (bare == "trot") {
    TrotParams p;
    FromJson(Section(params, "trot", empty, source), &p, source);
    return std::make_unique<TrotPolicy>(model, p, gravity_mps2);
  }
  throw InputError("", "policy", "unknown built-in policy '" + name + "' (known: stand, trot)");
}

void CheckBuiltinParams(const std::string& name, const nlohmann::json& params, const std::string& file,
                        const std::string& path) {
  const std::string bare = Bare(name);
  if (bare == "stand") {
    StandParams p;
    FromJson(params, &p, file, path);
  } else if (bare == "trot") {
    TrotParams p;
    FromJson(params, &p, file, path);
  } else {
    throw InputError(file, path, "unknown built-in policy '" + name + "' (known: stand, trot)");
  }
}

nlohmann::json MergeBuiltinParams(const std::string& name, nlohmann::json tuning_file, const nlohmann::json& overrides) {
  if (overrides.is_object() && !overrides.empty()) tuning_file[Bare(name)].merge_patch(overrides);
  return tuning_file;
}

nlohmann::json LoadBuiltinParams(const std::string& data_root, const std::string& robot_name) {
  const std::filesystem::path path =
      std::filesystem::path(data_root) / "policies" / "builtin" / "params" / (robot_name + ".json");
  if (!std::filesystem::exists(path)) return nlohmann::json::object();
  nlohmann::json j = ReadJsonFile(path.string(), "the tuning file");
  const JsonFields f(j, path.string(), "", kTuningFileFields);
  if (f.Has("schema_version") && f.Required("schema_version").Integer() != 1) {
    f.Fail("schema_version", "unsupported version (this build reads 1)");
  }
  if (const auto robot = f.Optional("robot"); robot && robot->String() != robot_name) {
    robot->Fail("is '" + robot->String() + "', but the file is the tuning of '" + robot_name + "'");
  }
  if (const auto source = f.Optional("source")) source->String();
  j["source"] = path.string();
  return j;
}

}  // namespace locobench::policies::builtin
