// NeuralPolicy: a policy package (policy.json + ONNX) driving a robot through the Policy interface.
//
//   auto package = LoadPolicyPackage("policies/playground-go1");          // immutable, shareable between threads
//   NeuralPolicy policy(package, robot_model);                            // per episode or per worker
//   policy.Reset(seed);  Action a = policy.Act(observation);
//
// Per Act: the declared terms are read from the Observation (robot q order), mapped to the policy's joint order by
// name, shaped (offset, scale, noise, clip), stacked per term oldest → newest, evaluated, and the output is mapped back
// to robot q order as q_target = offset + scale ⊙ clip(a) with the declared PD gains. Joints of the robot that the
// policy does not drive are held at the robot's default pose with the robot's gains.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "policies/neural/onnx_model.h"
#include "policies/neural/policy_spec.h"
#include "policies/policy.h"
#include "robots/robot_model.h"

namespace locobench::policies::neural {

// What is loaded: the spec and its model, checked against each other (input and output names exist; the observation
// terms add up to the model's input size; the output has one value per declared joint).
struct PolicyPackage {
  PolicySpec spec;
  std::shared_ptr<const OnnxModel> model;
  int input_index = 0;
  int output_index = 0;
};

// PATH: a policy folder or its policy.json. Throws InputError for any problem with either file.
std::shared_ptr<const PolicyPackage> LoadPolicyPackage(const std::string& path);

// A spec resolved against one robot. Throws InputError(policy.json, "joints[k]", ...) when a joint name is not the
// robot's, and for per-joint values the robot cannot supply (no gains, no default pose).
struct PolicyBinding {
  std::vector<int> q_index;         // policy joint k → robot q index
  Eigen::VectorXd default_q_policy;  // [rad] policy order: what joint positions are relative to
  Eigen::VectorXd action_offset;     // [rad] policy order
  Eigen::VectorXd action_scale;      // policy order
  Eigen::VectorXd kp, kd;            // robot q order (nq): the policy's gains on its joints, the robot's elsewhere
  Eigen::VectorXd hold_q;            // [rad] robot q order: targets of joints the policy does not drive
  int nq = 0;
};
PolicyBinding BindPolicy(const PolicySpec& spec, const robots::RobotModel& robot);

struct NeuralPolicyOptions {
  bool observation_noise = true;  // add the declared observation noise (off: evaluation without sensor noise)
};

class NeuralPolicy : public Policy {
 public:
  NeuralPolicy(std::shared_ptr<const PolicyPackage> package, const robots::RobotModel& robot,
               NeuralPolicyOptions options = {});
  // LoadPolicyPackage(path) then the constructor.
  static std::unique_ptr<NeuralPolicy> Load(const std::string& path, const robots::RobotModel& robot,
                                            NeuralPolicyOptions options = {});

  std::string name() const override { return package_->spec.name; }
  std::vector<ObservationTerm> required_terms() const override;
  double control_dt_s() const override { return package_->spec.control_dt_s; }
  void Reset(std::uint64_t seed) override;
  Action Act(const Observation& observation) override;

  const PolicyPackage& package() const { return *package_; }
  const PolicyBinding& binding() const { return binding_; }
  // The network input of the last Act (float32, as evaluated), and the gait clock g ∈ [0, 1) now.
  const std::vector<float>& last_network_input() const { return input_; }
  double gait_clock() const { return gait_clock_; }

 private:
  // One frame of a term, before shaping, in the policy's order.
  void RawTerm(const ObsTermSpec& term, const Observation& obs, Eigen::VectorXd* out) const;

  std::shared_ptr<const PolicyPackage> package_;
  PolicyBinding binding_;
  NeuralPolicyOptions options_;
  OnnxSession session_;
  std::mt19937_64 rng_;
  std::vector<std::vector<float>> history_;  // per term: history × size values, oldest first
  bool history_empty_ = true;
  Eigen::VectorXd last_action_;  // policy order: previous clipped network output
  double gait_clock_ = 0.0;
  std::vector<float> input_;
  std::vector<Eigen::VectorXd> frame_;  // per-term scratch
};

}  // namespace locobench::policies::neural
