// The student's policy package (docs/policies.md's format): the paper's actor observation layout on the robot's
// joints — the 5-frame proprioceptive history (projected gravity, base angular velocity, joint positions and
// velocities, with legged_gym's scales and noise), the velocity command and the gait (clock and parameters) — the
// config's action interface, and the trained actor as ONNX (policies/neural/ask1_actor.h).
//
// Training writes this package before its first step and reads the spec back from it, so the environments build
// their inputs from the very file a user evaluates.
#pragma once

#include <Eigen/Core>
#include <string>

#include <nlohmann/json.hpp>

#include "policies/neural/policy_spec.h"
#include "robots/robot_model.h"
#include "train/actor_critic.h"
#include "train/training_config.h"

namespace locobench::train {

inline constexpr char kStudentOnnxFile[] = "policy.onnx";

// policy.json of the student (model file kStudentOnnxFile beside it).
nlohmann::json StudentPolicyJson(const TrainingConfig& config, const robots::RobotModel& robot,
                                 const nlohmann::json& provenance);

// policy.json's "training" (policies/training_conditions.h) from the config: the gait at the middle of each of
// commands' gait ranges (the gait's phase offsets when it trains one gait; a body height only off the nominal), with
// the config's package_gait fields over it, and commands' ranges. A command curriculum's widening of vx_mps is not in
// it (the config's range is).
policies::TrainingConditions StudentTrainingConditions(const TrainingConfig& config);

// Writes dir/policy.json and dir/policy.onnx (atomically: temporary files, then renames) for the actor of theta, and
// returns the spec read back from dir/policy.json.
policies::neural::PolicySpec WriteStudentPolicy(const std::string& dir, const TrainingConfig& config,
                                                const robots::RobotModel& robot, const ActorCritic& model,
                                                const Eigen::VectorXf& theta, const nlohmann::json& provenance);

}  // namespace locobench::train
