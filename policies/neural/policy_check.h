// What `locobench policy inspect` reports: a package's model and specs, and its check against a robot.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "policies/neural/neural_policy.h"
#include "robots/robot_model.h"

namespace locobench::policies::neural {

struct PolicyCheckItem {
  enum class Level { kOk, kWarning, kError };
  Level level = Level::kOk;
  std::string field;    // policy.json field the item is about ("joints[3]", "robot", ...)
  std::string message;
};

struct PolicyCheck {
  std::vector<PolicyCheckItem> items;
  bool ok() const;                          // no kError item
  const PolicyCheckItem* first_error() const;
};

// Checks the package against a robot: the robot is the one the package names, every joint name exists, the policy
// drives each robot joint at most once, the robot joints it leaves out (warning), the default pose and action offset
// within joint limits, the gains the robot or the policy supplies, and the network sizes (as LoadPolicyPackage did).
PolicyCheck CheckPolicyAgainstRobot(const PolicyPackage& package, const robots::RobotModel& robot);

// The model (inputs, outputs and their shapes, operators, opset, producer, parameter count) and the specs.
nlohmann::json DescribePolicyPackage(const PolicyPackage& package);
nlohmann::json PolicyCheckToJson(const PolicyCheck& check);

// Human-readable report of both (policy inspect without --json).
std::string FormatPolicyReport(const PolicyPackage& package, const PolicyCheck* check);

}  // namespace locobench::policies::neural
