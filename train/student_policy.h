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

// Writes dir/policy.json and dir/policy.onnx (atomically: temporary files, then renames) for the actor of theta, and
// returns the spec read back from dir/policy.json.
policies::neural::PolicySpec WriteStudentPolicy(const std::string& dir, const TrainingConfig& config,
                                                const robots::RobotModel& robot, const ActorCritic& model,
                                                const Eigen::VectorXf& theta, const nlohmann::json& provenance);

}  // namespace locobench::train
