// Factory of the built-in controllers named in suites as builtin:NAME.
#pragma once

#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "common/gravity.h"
#include "policies/policy.h"
#include "robots/robot_model.h"

namespace locobench::policies::builtin {

// NAME is "stand" or "trot" (a leading "builtin:" is accepted). `params` may be empty (null or {}): defaults; an object
// with "stand"/"trot" sections (the per-robot file format) or the fields of that policy's params directly.
// Throws InputError for an unknown name or bad parameters.
// `gravity_mps2`: the world's gravity, which the controllers' weight feed-forward carries.
std::unique_ptr<Policy> MakeBuiltinPolicy(const std::string& name, const robots::RobotModel& model,
                                          const nlohmann::json& params, double gravity_mps2 = kDefaultGravity_mps2);

// Checks a policy's own parameter fields (a suite's "params" for builtin:NAME): InputError(file, path.key, ...) for
// unknown keys, wrong types and values out of range, before anything runs.
void CheckBuiltinParams(const std::string& name, const nlohmann::json& params, const std::string& file,
                        const std::string& path);

// The parameters builtin:NAME runs with on a robot: the robot's tuning file (LoadBuiltinParams) with `overrides` (the
// policy's own fields, a suite's "params") merged into its section.
nlohmann::json MergeBuiltinParams(const std::string& name, nlohmann::json tuning_file, const nlohmann::json& overrides);

// policies/builtin/params/<robot>.json under data_root (the source tree or $LOCOBENCH_HOME), parsed; an empty object
// when the robot has no tuning file.
nlohmann::json LoadBuiltinParams(const std::string& data_root, const std::string& robot_name);

}  // namespace locobench::policies::builtin
