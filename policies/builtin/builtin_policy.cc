#include "policies/builtin/builtin_policy.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/json_fields.h"
#include "policies/builtin/stand_policy.h"
#include "policies/builtin/trot_params.h"
#include "policies/builtin/trot_policy.h"

namespace locobench::policies::builtin {
namespace {

// The section of `params` for policy `key`: params[key] if the file format is used, else params itself.
const nlohmann::json& Section(const nlohmann::json& params, const char* key, const nlohmann::json& empty) {
  if (params.is_null()) return empty;
  if (!params.is_object()) throw InputError("", "params", "expected a JSON object");
  if (params.contains("stand") || params.contains("trot") || params.contains("schema_version") ||
      params.contains("source")) {
    auto it = params.find(key);
    return it == params.end() ? empty : *it;
  }
  return params;
}

}  // namespace

std::unique_ptr<Policy> MakeBuiltinPolicy(const std::string& name, const robots::RobotModel& model,
                                          const nlohmann::json& params, double gravity_mps2) {
  const std::string bare = name.rfind("builtin:", 0) == 0 ? name.substr(8) : name;
  const nlohmann::json empty = nlohmann::json::object();
  const std::string source = params.is_object() && params.contains("source") ? params["source"].get<std::string>() : "";
  if (bare == "stand") {
    StandParams p;
    FromJson(Section(params, "stand", empty), &p, source);
    return std::make_unique<StandPolicy>(model, p, gravity_mps2);
  }
  if (bare == "trot") {
    TrotParams p;
    FromJson(Section(params, "trot", empty), &p, source);
    return std::make_unique<TrotPolicy>(model, p, gravity_mps2);
  }
  throw InputError("", "policy", "unknown built-in policy '" + name + "' (known: stand, trot)");
}

nlohmann::json LoadBuiltinParams(const std::string& data_root, const std::string& robot_name) {
  const std::filesystem::path path =
      std::filesystem::path(data_root) / "policies" / "builtin" / "params" / (robot_name + ".json");
  if (!std::filesystem::exists(path)) return nlohmann::json::object();
  nlohmann::json j = ReadJsonFile(path.string(), "the tuning file");
  if (!j.is_object()) throw InputError(path.string(), "", "expected a JSON object");
  j["source"] = path.string();
  return j;
}

}  // namespace locobench::policies::builtin
