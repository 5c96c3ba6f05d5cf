// What a policy package says about the conditions it was trained under (policy.json's "training", docs/policies.md):
// the gait command its training gave it, and the ranges its commands were drawn from. With the package's robot,
// control period and PD gains (policy.json's robot, control_dt_s, action.kp/kd) this is its contract: a suite that
// sets no gait runs the package on its own gait, and commands outside the ranges are flagged.
#pragma once

#include <array>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/json_fields.h"
#include "common/velocity_command.h"
#include "policies/policy.h"

namespace locobench::policies {

struct TrainingConditions {
  // The gait fields its training commanded (any subset of a suite's "gait"), as written: laid over the defaults
  // before a suite's and a policy entry's gait fields.
  nlohmann::json gait = nlohmann::json::object();
  // Command name → [low, high] it was trained on: vx_mps, vy_mps, yaw_rate_radps, frequency_hz, stance_ratio,
  // swing_height_m, body_height_offset_m (about the robot's nominal height).
  std::map<std::string, std::array<double, 2>> command_ranges;
};

inline constexpr const char* kCommandRangeNames[] = {
    "vx_mps", "vy_mps", "yaw_rate_radps", "frequency_hz", "stance_ratio", "swing_height_m", "body_height_offset_m"};

// Reads policy.json's "training" object; errors name its fields ("training.command_ranges.vx_mps: ...").
TrainingConditions ParseTrainingConditions(const JsonValue& training);
nlohmann::json TrainingConditionsToJson(const TrainingConditions& conditions);

// The gait a package's gait fields give over the defaults (GaitCommand{}).
GaitCommand PackageGait(const TrainingConditions& conditions);

// What of a gait and a command schedule lies outside the trained ranges, one message each
// ("vx_mps 1.2 outside the trained [0.2, 0.8]"); yaw rates of heading segments are the controller's, and the body
// height (absolute in a gait, an offset in the ranges) is recorded, not checked.
std::vector<std::string> OutsideTrainedRanges(const TrainingConditions& conditions, const GaitCommand& gait);
std::vector<std::string> OutsideTrainedRanges(const TrainingConditions& conditions,
                                              const std::vector<CommandSegment>& schedule);

}  // namespace locobench::policies
