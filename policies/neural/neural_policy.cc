#include "policies/neural/neural_policy.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/error.h"

namespace locobench::policies::neural {
namespace {

// Uniform in [-1, 1) from one draw (fixed algorithm, unlike std::uniform_real_distribution).
double UniformSymmetric(std::mt19937_64* rng) {
  return 2.0 * (static_cast<double>((*rng)() >> 11) * 0x1.0p-53) - 1.0;
}

double Component(const Eigen::VectorXd& v, int k) { return v.size() == 1 ? v(0) : v(k); }

// Walk-these-ways foot phases (reference-facts §5): FL = g + p + o + b, FR = g + o, RL = g + b, RR = g + p, each
// warped so that the stance part [0, d) maps onto [0, 0.5).
std::array<double, 4> FootPhases(double g, const GaitCommand& gait) {
  const auto [p, o, b] = gait.phase_offsets;
  std::array<double, 4> phase{g + p + o + b, g + o, g + b, g + p};
  const double d = std::clamp(gait.stance_ratio, 1e-3, 1.0 - 1e-3);
  for (double& t : phase) {
    t -= std::floor(t);
    t = t < d ? 0.5 * t / d : 0.5 + 0.5 * (t - d) / (1.0 - d);
  }
  return phase;
}

}  // namespace

std::shared_ptr<const PolicyPackage> LoadPolicyPackage(const std::string& path) {
  auto package = std::make_shared<PolicyPackage>();
  package->spec = LoadPolicySpec(path);
  const PolicySpec& spec = package->spec;
  package->model = OnnxModel::Load(spec.model.onnx_path);
  const OnnxModel& model = *package->model;
  auto names = [](const std::vector<TensorInfo>& infos) {
    std::string s;
    for (const TensorInfo& t : infos) s += (s.empty() ? "'" : ", '") + t.name + "'";
    return s;
  };
  package->input_index = model.FindInput(spec.model.input);
  if (package->input_index < 0) {
    throw InputError(spec.source, "model.input",
                     "'" + spec.model.input + "' is not an input of " + spec.model.onnx_path + " (inputs: " +
                         names(model.inputs()) + ")");
  }
  if (model.inputs().size() != 1) {
    throw InputError(spec.source, "model", "the model has " + std::to_string(model.inputs().size()) +
                                               " inputs; neural policies take one (recurrent states are not supported)");
  }
  package->output_index = model.FindOutput(spec.model.output);
  if (package->output_index < 0) {
    throw InputError(spec.source, "model.output",
                     "'" + spec.model.output + "' is not an output of " + spec.model.onnx_path + " (outputs: " +
                         names(model.outputs()) + ")");
  }
  const std::int64_t n_in = model.inputs()[static_cast<size_t>(package->input_index)].numel();
  if (n_in != spec.observation_size()) {
    throw InputError(spec.source, "observation",
                     "the terms add up to " + std::to_string(spec.observation_size()) + " values but input '" +
                         spec.model.input + "' of the model takes " + std::to_string(n_in));
  }
  std::int64_t n_out = 1;
  for (std::int64_t d : model.output_shapes()[static_cast<size_t>(package->output_index)]) n_out *= d;
  if (n_out != spec.num_joints()) {
    throw InputError(spec.source, "joints",
                     std::to_string(spec.num_joints()) + " joints declared but output '" + spec.model.output +
                         "' of the model has " + std::to_string(n_out) + " values");
  }
  return package;
}

PolicyBinding BindPolicy(const PolicySpec& spec, const robots::RobotModel& robot) {
  PolicyBinding b;
  b.nq = robot.nq();
  const int nj = spec.num_joints();
  const robots::RobotConfig& config = robot.config();
  const bool robot_has_default = config.default_q.size() == b.nq;
  for (int k = 0; k < nj; ++k) {
    const std::string& name = spec.joints[static_cast<size_t>(k)];
    const auto joint = robot.FindJoint(name);
    if (!joint) {
      std::string known;
      for (const robots::Joint& j : robot.joints()) known += (known.empty() ? "" : ", ") + j.name;
      throw InputError(spec.source, "joints[" + std::to_string(k) + "]",
                       "robot '" + robot.name() + "' has no joint '" + name + "' (its joints: " + known + ")");
    }
    b.q_index.push_back(robot.joints()[static_cast<size_t>(*joint)].q_index);
  }
  b.hold_q = robot_has_default ? config.default_q : Eigen::VectorXd::Zero(b.nq);
  b.default_q_policy.resize(nj);
  if (spec.default_joint_positions) {
    b.default_q_policy = *spec.default_joint_positions;
  } else {
    if (!robot_has_default) {
      throw InputError(spec.source, "default_joint_positions",
                       "not given and robot '" + robot.name() + "' has no default pose");
    }
    for (int k = 0; k < nj; ++k) b.default_q_policy(k) = config.default_q(b.q_index[static_cast<size_t>(k)]);
  }
  b.action_offset = spec.action.offset ? *spec.action.offset : b.default_q_policy;
  b.action_scale.resize(nj);
  for (int k = 0; k < nj; ++k) b.action_scale(k) = Component(spec.action.scale, k);

  auto gains = [&](const Eigen::VectorXd& declared, const Eigen::VectorXd& robot_gains, const char* field) {
    if (robot_gains.size() != b.nq && declared.size() == 0) {
      throw InputError(spec.source, field, "not given and robot '" + robot.name() + "' declares no gains");
    }
    Eigen::VectorXd out = robot_gains.size() == b.nq ? robot_gains : Eigen::VectorXd::Zero(b.nq);
    if (declared.size() > 0) {
      for (int k = 0; k < nj; ++k) out(b.q_index[static_cast<size_t>(k)]) = Component(declared, k);
    }
    return out;
  };
  b.kp = gains(spec.action.kp, config.kp, "action.kp");
  b.kd = gains(spec.action.kd, config.kd, "action.kd");
  return b;
}

NeuralPolicy::NeuralPolicy(std::shared_ptr<const PolicyPackage> package, const robots::RobotModel& robot,
                           NeuralPolicyOptions options)
    : package_(std::move(package)),
      binding_(BindPolicy(package_->spec, robot)),
      options_(options),
      session_(package_->model) {
  const PolicySpec& spec = package_->spec;
  for (const ObsTermSpec& term : spec.observation) {
    history_.emplace_back(static_cast<size_t>(term.total_size()), 0.0f);
    frame_.emplace_back(term.size);
  }
  input_.assign(static_cast<size_t>(spec.observation_size()), 0.0f);
  Reset(0);
}

std::unique_ptr<NeuralPolicy> NeuralPolicy::Load(const std::string& path, const robots::RobotModel& robot,
                                                  NeuralPolicyOptions options) {
  return std::make_unique<NeuralPolicy>(LoadPolicyPackage(path), robot, options);
}

std::vector<ObservationTerm> NeuralPolicy::required_terms() const {
  std::vector<ObservationTerm> terms;
  auto add = [&terms](ObservationTerm t) {
    if (std::find(terms.begin(), terms.end(), t) == terms.end()) terms.push_back(t);
  };
  for (const ObsTermSpec& term : package_->spec.observation) {
    switch (term.term) {
      case ObsTerm::kBaseLinearVelocity: add(ObservationTerm::kBaseLinearVelocity); break;
      case ObsTerm::kBaseAngularVelocity: add(ObservationTerm::kBaseAngularVelocity); break;
      case ObsTerm::kProjectedGravity: add(ObservationTerm::kProjectedGravity); break;
      case ObsTerm::kVelocityCommand: add(ObservationTerm::kVelocityCommand); break;
      case ObsTerm::kJointPositions: add(ObservationTerm::kJointPositions); break;
      case ObsTerm::kJointVelocities: add(ObservationTerm::kJointVelocities); break;
      case ObsTerm::kLastAction: break;  // kept by the policy itself
      case ObsTerm::kHeightScan: add(ObservationTerm::kHeightScan); break;
      case ObsTerm::kGaitClock:
      case ObsTerm::kGaitParameters: add(ObservationTerm::kGaitCommand); break;
      case ObsTerm::kFootContacts: add(ObservationTerm::kFootContacts); break;
    }
  }
  return terms;
}

void NeuralPolicy::Reset(std::uint64_t seed) {
  rng_.seed(seed);
  history_empty_ = true;
  for (std::vector<float>& h : history_) std::fill(h.begin(), h.end(), 0.0f);
  last_action_ = Eigen::VectorXd::Zero(package_->spec.num_joints());
  gait_clock_ = 0.0;
}

void NeuralPolicy::RawTerm(const ObsTermSpec& term, const Observation& obs, Eigen::VectorXd* out) const {
  const auto& q_index = binding_.q_index;
  const int nj = static_cast<int>(q_index.size());
  switch (term.term) {
    case ObsTerm::kBaseLinearVelocity: *out = obs.v_B; break;
    case ObsTerm::kBaseAngularVelocity: *out = obs.w_B; break;
    case ObsTerm::kProjectedGravity: *out = obs.projected_gravity_B; break;
    case ObsTerm::kVelocityCommand:
      *out = Eigen::Vector3d(obs.command.vx_mps, obs.command.vy_mps, obs.command.yaw_rate_radps);
      break;
    case ObsTerm::kJointPositions:
      LOCO_DEMAND(obs.q.size() == binding_.nq, "Observation::q is not in the robot's q size");
      for (int k = 0; k < nj; ++k) (*out)(k) = obs.q(q_index[static_cast<size_t>(k)]) - binding_.default_q_policy(k);
      break;
    case ObsTerm::kJointVelocities:
      LOCO_DEMAND(obs.qd.size() == binding_.nq, "Observation::qd is not in the robot's q size");
      for (int k = 0; k < nj; ++k) (*out)(k) = obs.qd(q_index[static_cast<size_t>(k)]);
      break;
    case ObsTerm::kLastAction: *out = last_action_; break;
    case ObsTerm::kHeightScan:
      LOCO_DEMAND(obs.height_scan.size() == term.size,
                  "Observation::height_scan has " + std::to_string(obs.height_scan.size()) + " points, the policy " +
                      package_->spec.name + " expects " + std::to_string(term.size));
      *out = obs.height_scan;
      break;
    case ObsTerm::kGaitClock: {
      const std::array<double, 4> phase = FootPhases(gait_clock_, obs.gait);
      for (int leg = 0; leg < 4; ++leg) {
        (*out)(leg) = std::sin(2.0 * std::numbers::pi * phase[static_cast<size_t>(leg)]);
        (*out)(4 + leg) = std::cos(2.0 * std::numbers::pi * phase[static_cast<size_t>(leg)]);
      }
      break;
    }
    case ObsTerm::kGaitParameters:
      *out = Eigen::Vector4d(obs.gait.frequency_hz, obs.gait.stance_ratio, obs.gait.body_height_m,
                             obs.gait.swing_height_m);
      break;
    case ObsTerm::kFootContacts:
      for (int leg = 0; leg < 4; ++leg) (*out)(leg) = obs.foot_contacts[static_cast<size_t>(leg)] ? 1.0 : 0.0;
      break;
  }
}

Action NeuralPolicy::Act(const Observation& observation) {
  const PolicySpec& spec = package_->spec;
  size_t cursor = 0;
  for (size_t t = 0; t < spec.observation.size(); ++t) {
    const ObsTermSpec& term = spec.observation[t];
    Eigen::VectorXd& frame = frame_[t];
    RawTerm(term, observation, &frame);
    for (int k = 0; k < term.size; ++k) {
      double x = frame(k) + Component(term.offset, k);
      const double noise = Component(term.noise, k);
      if (options_.observation_noise && noise > 0.0) x += noise * UniformSymmetric(&rng_);
      frame(k) = std::clamp(Component(term.scale, k) * x, term.clip_lo, term.clip_hi);
    }
    // History: shift one frame towards the front, newest at the back; the first frame of an episode fills all slots.
    std::vector<float>& h = history_[t];
    const auto n = static_cast<size_t>(term.size);
    const size_t frames = history_empty_ ? static_cast<size_t>(term.history) : 1;
    if (!history_empty_) std::copy(h.begin() + static_cast<std::ptrdiff_t>(n), h.end(), h.begin());
    for (size_t f = 0; f < frames; ++f) {
      float* dst = h.data() + h.size() - (f + 1) * n;
      for (size_t k = 0; k < n; ++k) dst[k] = static_cast<float>(frame(static_cast<Eigen::Index>(k)));
    }
    std::copy(h.begin(), h.end(), input_.begin() + static_cast<std::ptrdiff_t>(cursor));
    cursor += h.size();
  }
  history_empty_ = false;

  session_.SetInput(package_->input_index, input_.data(), static_cast<std::int64_t>(input_.size()));
  session_.Run();
  const std::vector<float>& out = session_.output(package_->output_index).f;

  const int nj = spec.num_joints();
  Action action;
  action.raw.resize(nj);
  action.q_target = binding_.hold_q;
  action.kp = binding_.kp;
  action.kd = binding_.kd;
  action.tau_ff = Eigen::VectorXd::Zero(binding_.nq);
  for (int k = 0; k < nj; ++k) {
    const double a = std::clamp(static_cast<double>(out[static_cast<size_t>(k)]), -spec.action.clip, spec.action.clip);
    action.raw(k) = a;
    action.q_target(binding_.q_index[static_cast<size_t>(k)]) = binding_.action_offset(k) + binding_.action_scale(k) * a;
  }
  last_action_ = action.raw;
  // The clock advances after use, so the first step of an episode sees g = 0.
  gait_clock_ += spec.control_dt_s * observation.gait.frequency_hz;
  gait_clock_ -= std::floor(gait_clock_);
  return action;
}

}  // namespace locobench::policies::neural
