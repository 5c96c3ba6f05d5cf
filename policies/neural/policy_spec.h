// A policy package's declared interface: policies/<name>/policy.json (format: docs/policies.md). Plain data, parsed
// and checked here; binding it to a robot (joint names → q indices) is policy_binding.h.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace locobench::policies::neural {

// The observation catalogue (docs/policies.md "Observation terms"). Values are in the policy's joint order.
enum class ObsTerm {
  kBaseLinearVelocity,   // v_B [m/s] (3), privileged
  kBaseAngularVelocity,  // w_B [rad/s] (3)
  kProjectedGravity,     // gravity direction in B (3)
  kVelocityCommand,      // vx [m/s], vy [m/s], yaw rate [rad/s] (3)
  kJointPositions,       // q − q_default [rad] (njoint)
  kJointVelocities,      // q̇ [rad/s] (njoint)
  kLastAction,           // the policy's previous network output after clipping (njoint)
  kHeightScan,           // Observation::height_scan (187), privileged
  kGaitClock,            // sin(2π t′_leg) for FL, FR, RL, RR, then cos(2π t′_leg) (8)
  kGaitParameters,       // frequency [Hz], stance ratio, body height [m], swing height [m] (4)
  kFootContacts,         // 1 in contact, 0 not, FL, FR, RL, RR (4)
};

// The policy.json name of a term ("base_linear_velocity", ...), and the inverse (nullopt when unknown).
const char* ObsTermName(ObsTerm term);
std::optional<ObsTerm> ObsTermFromName(const std::string& name);
// All catalogue names, for error messages and docs.
std::vector<std::string> ObsTermNames();
// Values one frame of the term has.
int ObsTermSize(ObsTerm term, int num_joints, int height_scan_size);

// value = clip(scale ⊙ (x + offset + noise)), noise ~ U(±noise) per component; `history` frames stacked oldest → newest.
// scale, offset and noise hold 1 value (applied to every component) or one per component.
struct ObsTermSpec {
  ObsTerm term = ObsTerm::kBaseAngularVelocity;
  Eigen::VectorXd scale = Eigen::VectorXd::Ones(1);
  Eigen::VectorXd offset = Eigen::VectorXd::Zero(1);
  Eigen::VectorXd noise = Eigen::VectorXd::Zero(1);
  double clip_lo = -std::numeric_limits<double>::infinity();
  double clip_hi = std::numeric_limits<double>::infinity();
  int history = 1;
  int size = 0;  // values per frame (resolved)
  int total_size() const { return size * history; }
};

struct ActionSpec {
  // target q = offset + scale ⊙ clip(a). offset: the default pose (default_joint_positions, else the robot's) unless
  // given per joint.
  std::optional<Eigen::VectorXd> offset;         // policy joint order [rad]
  Eigen::VectorXd scale = Eigen::VectorXd::Ones(1);  // 1 or njoint values
  double clip = std::numeric_limits<double>::infinity();  // |a| ≤ clip before scaling
  // PD gains: 1 or njoint values; empty: the robot's robot.json gains.
  Eigen::VectorXd kp, kd;
};

struct ModelSpec {
  std::string onnx_path;     // resolved absolute path
  std::string input = "obs";
  std::string output = "actions";
};

struct PolicySpec {
  int schema_version = 1;
  std::string name;
  std::string robot;                  // the robot it was made for (robot name as in robots/)
  std::string description;
  std::vector<std::string> joints;    // the policy's joint order, by robot joint name
  std::optional<Eigen::VectorXd> default_joint_positions;  // policy order [rad]; nullopt: the robot's default_q
  std::vector<ObsTermSpec> observation;
  ActionSpec action;
  double control_dt_s = 0.02;
  ModelSpec model;
  int height_scan_size = 187;
  nlohmann::json provenance = nlohmann::json::object();
  std::string source;                 // the policy.json path

  int num_joints() const { return static_cast<int>(joints.size()); }
  int observation_size() const;       // sum of every term's size × history
};

// PATH is a policy folder (holding policy.json) or a policy.json file. Throws InputError(file, field, ...) for a
// missing file, bad JSON, a missing or ill-typed field, an unknown term, a vector of the wrong length or a missing ONNX.
PolicySpec LoadPolicySpec(const std::string& path);
// The same from parsed JSON; `file` names it in errors and `dir` resolves the relative ONNX path.
PolicySpec ParsePolicySpec(const nlohmann::json& j, const std::string& file, const std::string& dir);

// Machine-readable form of a spec (policy inspect --json): the fields of policy.json, resolved.
nlohmann::json PolicySpecToJson(const PolicySpec& spec);

}  // namespace locobench::policies::neural
