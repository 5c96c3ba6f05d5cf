// sim::World: one robot in one Bullet world over flat ground or a Heightfield. This is the only place (with the rest
// of sim/) where Bullet appears; the header keeps it behind a pointer.
//
// A World is per-episode state (the "Data" of the Model/Data split): it borrows an immutable RobotModel and
// Heightfield, which must outlive it, and owns everything Bullet. Stepping is deterministic: the same inputs give
// bit-identical states.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "common/gravity.h"
#include "robots/robot_model.h"
#include "robots/robot_state.h"
#include "sim/heightfield_ground.h"

namespace locobench::terrains {
class Heightfield;
}

namespace locobench::sim {

struct WorldConfig {
  double dt_s = 0.005;               // physics step [s]
  double friction = 1.0;             // ground and feet friction coefficient (Bullet multiplies the two: set both)
  int solver_iterations = 10;        // PGS iterations
  double gravity_mps2 = kDefaultGravity_mps2;  // [m/s²] along −z
  double added_base_mass_kg = 0.0;   // domain randomisation: added to the base body, its inertia unchanged (legged_gym)
  GroundShape ground_shape = GroundShape::kAuto;  // the Bullet shape of a terrain (heightfield_ground.h)
};

struct InitialState {
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Quaterniond R_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d v_WB_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_WB_W = Eigen::Vector3d::Zero();
  Eigen::VectorXd q;   // (nq); empty: the model's default pose
  Eigen::VectorXd qd;  // (nq); empty: zero
};

class World {
 public:
  // terrain == nullptr: a flat ground plane at z = 0. Builds the Bullet world once and places the robot at `initial`.
  World(const robots::RobotModel& model, const terrains::Heightfield* terrain, const WorldConfig& config,
        const InitialState& initial);
  // The same with the robot in its default pose at its spawn height above z = 0, at the origin.
  World(const robots::RobotModel& model, const terrains::Heightfield* terrain, const WorldConfig& config = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Builds the Bullet world anew (nothing is carried over from an earlier episode, so a reset World behaves exactly
  // like a new one) and places the robot.
  void Reset(const InitialState& initial);

  // One physics step with explicit joint torques, clamped to the model's effort limits.
  void StepTorque(const Eigen::VectorXd& tau);
  // One physics step of PD actuation: tau = kp ∘ (q_target − q) − kd ∘ q̇ + tau_ff, evaluated on this step's state,
  // then clamped.
  void StepPd(const Eigen::VectorXd& q_target, const Eigen::VectorXd& kp, const Eigen::VectorXd& kd,
              const Eigen::VectorXd& tau_ff);

  // Sets the base velocity (pushes in domain randomisation).
  void SetBaseVelocity(const Eigen::Vector3d& v_WB_W, const Eigen::Vector3d& w_WB_W);

  // State after the last step (or reset); contact forces are those of the last step.
  const robots::RobotState& state() const;
  // X_WL of every model link as Bullet has them after the last step (for checks against robots::ComputeLinkPoses).
  const std::vector<Eigen::Isometry3d>& link_poses() const;
  // Robot–ground contact points of the last step (what the solver works on; for benchmarks).
  int ground_contact_points() const;
  const robots::RobotModel& model() const;
  const WorldConfig& config() const;
  // The joint block of the inverse mass matrix of the whole floating-base system at the current configuration
  // (nq × nq, robot q order) [1/(kg·m²)]: column j is the joint accelerations per unit torque at joint j with the base
  // free, no contacts and no other torques, which is what one explicit step does with it (sim/pd_stability.h).
  Eigen::MatrixXd JointInverseInertia() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace locobench::sim
