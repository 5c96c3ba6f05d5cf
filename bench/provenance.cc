#include "bench/provenance.h"

#include "common/json_fields.h"
#include "common/sha256.h"
#include "policies/gait_json.h"

namespace locobench::bench {
namespace {

nlohmann::json FileEntry(const std::string& path) {
  return {{"path", path}, {"sha256", path.empty() ? "" : FileSha256Hex(path)}};
}

}  // namespace

nlohmann::json SuiteInputs(const Suite& suite, const SuiteResources& resources) {
  nlohmann::json inputs;
  inputs["suite"] = FileEntry(suite.file);
  inputs["robots"] = nlohmann::json::array();
  for (size_t r = 0; r < resources.robots.size(); ++r) {
    const robots::RobotConfig& config = resources.robots[r].config();
    nlohmann::json robot{
        {"name", suite.robot_labels[r]}, {"spec", suite.robots[r]}, {"urdf", FileEntry(config.urdf_path)}};
    if (!config.robot_json_path.empty()) robot["robot_json"] = FileEntry(config.robot_json_path);
    inputs["robots"].push_back(std::move(robot));
  }
  inputs["policies"] = nlohmann::json::array();
  for (size_t p = 0; p < suite.policies.size(); ++p) {
    const PolicyRef& ref = suite.policies[p];
    nlohmann::json policy{{"label", ref.label}, {"name", ref.name}};
    if (!ref.params.empty()) policy["suite_params"] = ref.params;
    if (const auto& package = resources.packages[p]) {
      policy["policy_json"] = FileEntry(package->spec.source);
      policy["onnx"] = FileEntry(package->spec.model.onnx_path);
      policy["trained_robot"] = package->spec.robot;
      // The robots it runs on that it was not trained for: a transfer test the suite asked for by name.
      nlohmann::json transfer = nlohmann::json::array();
      for (size_t r = 0; r < resources.robots.size(); ++r) {
        if (ref.RunsOn(suite.robots[r]) && resources.robots[r].name() != package->spec.robot) {
          transfer.push_back(suite.robot_labels[r]);
        }
      }
      if (!transfer.empty()) policy["transfer_to"] = std::move(transfer);
      // Its contract and what the suite asked of it (docs/results.md "context.inputs").
      policy["training"] = policies::TrainingConditionsToJson(ref.training);
      policy["outside_training"] = ref.outside_training;
    } else if (ref.package_path.empty()) {
      // Per robot: the tuning file it read and the parameters it ran with.
      nlohmann::json per_robot = nlohmann::json::object();
      for (size_t r = 0; r < resources.robots.size(); ++r) {
        if (!ref.RunsOn(suite.robots[r])) continue;
        const nlohmann::json& tuning = resources.builtin_params[p][r];  // the whole file, the suite's params merged
        const std::string section = ref.name.substr(ref.name.find(':') + 1);
        nlohmann::json entry;
        if (tuning.contains("source")) {
          entry["tuning_file"] = FileEntry(tuning["source"].get<std::string>());
        } else {
          entry["untuned"] = true;  // no tuning file for this robot: the controller's defaults
        }
        entry["params"] = tuning.value(section, nlohmann::json::object());
        per_robot[suite.robot_labels[r]] = std::move(entry);
      }
      policy["builtin"] = std::move(per_robot);
    }
    // The gait its episodes had (for a policy that does not read a gait: what it was given).
    policy["gait"] = WriteJsonObject(ref.gait.value_or(suite.gait));
    inputs["policies"].push_back(std::move(policy));
  }
  return inputs;
}

}  // namespace locobench::bench
