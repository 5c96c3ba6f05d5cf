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
  j["training"] = policies::TrainingConditionsToJson(StudentTrainingConditions(config));
  j["provenance"] = provenance;
  return j;
}

policies::TrainingConditions StudentTrainingConditions(const TrainingConfig& config) {
  const CommandRanges& c = config.commands;
  const auto mid = [](const Range& r) { return 0.5 * (r.lo + r.hi); };
  policies::TrainingConditions t;
  t.gait = {{"frequency_hz", mid(c.frequency_hz)},
            {"stance_ratio", mid(c.stance_ratio)},
            {"swing_height_m", mid(c.swing_height_m)}};
  if (c.gaits.size() == 1) {
    t.gait["phase_offsets"] = policies::GaitPhaseOffsets(c.gaits.front());
  }
  if (mid(c.body_height_offset_m) != 0.0) {
    t.gait["body_height_m"] = c.nominal_body_height_m + mid(c.body_height_offset_m);
  }
  for (const auto& [name, value] : config.package_gait.items()) t.gait[name] = value;
  t.command_ranges = {{"vx_mps", {c.vx_mps.lo, c.vx_mps.hi}},
                      {"vy_mps", {c.vy_mps.lo, c.vy_mps.hi}},
                      {"yaw_rate_radps", {c.yaw_rate_radps.lo, c.yaw_rate_radps.hi}},
                      {"frequency_hz", {c.frequency_hz.lo, c.frequency_hz.hi}},
                      {"stance_ratio", {c.stance_ratio.lo, c.stance_ratio.hi}},
                      {"swing_height_m", {c.swing_height_m.lo, c.swing_height_m.hi}},
                      {"body_height_offset_m", {c.body_height_offset_m.lo, c.body_height_offset_m.hi}}};
  return t;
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
