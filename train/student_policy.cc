#include "train/student_policy.h"

#include <filesystem>

#include "common/error.h"
#include "common/output_file.h"
#include "policies/neural/ask1_actor.h"

namespace locobench::train {

using nlohmann::json;

json StudentPolicyJson(const TrainingConfig& config, const robots::RobotModel& robot, const json& provenance) {
  json joints = json::array();
  for (const robots::Joint& joint : robot.joints()) joints.push_back(joint.name);
  LOCO_DEMAND(joints.size() == 12, "the paper's actor drives 12 joints");
  json j;
  j["schema_version"] = 1;
  j["name"] = config.name;
  j["robot"] = robot.name();
  j["description"] = config.description;
  j["joints"] = joints;
  // legged_gym's observation scales and noise (reference-facts.md §3); history 5 as the paper's encoder.
  j["observation"] = json::array({
      {{"term", "projected_gravity"}, {"history", 5}, {"noise", 0.05}, {"clip", 100}},
      {{"term", "base_angular_velocity"}, {"history", 5}, {"scale", 0.25}, {"noise", 0.2}, {"clip", 100}},
      {{"term", "joint_positions"}, {"history", 5}, {"noise", 0.01}, {"clip", 100}},
      {{"term", "joint_velocities"}, {"history", 5}, {"scale", 0.05}, {"noise", 1.5}, {"clip", 100}},
      {{"term", "velocity_command"}, {"scale", {2.0, 2.0, 0.25}}, {"clip", 100}},
      {{"term", "gait_clock"}},
      {{"term", "gait_parameters"}},
  });
  j["action"] = {{"offset", "default"},
                 {"scale", config.student.action_scale},
                 {"clip", 100},
                 {"kp", config.student.kp},
                 {"kd", config.student.kd}};
  j["control_dt_s"] = config.control_dt_s;
  j["model"] = {{"onnx", kStudentOnnxFile}, {"input", "obs"}, {"output", "actions"}};
  j["provenance"] = provenance;
  return j;
}

policies::neural::PolicySpec WriteStudentPolicy(const std::string& dir, const TrainingConfig& config,
                                                const robots::RobotModel& robot, const ActorCritic& model,
                                                const Eigen::VectorXf& theta, const json& provenance) {
  std::filesystem::create_directories(dir);
  std::vector<std::pair<std::string, std::string>> metadata{{"locobench.policy", config.name},
                                                            {"locobench.provenance", provenance.dump()}};
  WriteFileAtomically(
      dir + "/" + kStudentOnnxFile,
      policies::neural::WriteAsk1ActorOnnx(model.config().actor, model.ToAsk1ActorWeights(theta), metadata));
  WriteFileAtomically(dir + "/policy.json", StudentPolicyJson(config, robot, provenance).dump(2) + "\n");
  return policies::neural::LoadPolicySpec(dir + "/policy.json");
}

}  // namespace locobench::train
