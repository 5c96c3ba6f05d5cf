// One swing foot of builtin:trot's perceptive mode (docs/trot.md "Perceptive mode"): the foothold is searched where
// the Raibert target will be in the world when the foot lands, the swing lifts the foot above the highest terrain
// between its lift-off spot and that foothold before it moves, and lands it at the foothold's height.
//
// The trajectory runs in the yaw-aligned base frame H from where the foot lifted off to the Raibert target plus the
// foothold's offset from it, as the blind swing does: a swing between world-fixed points was tried and made the feet
// lag at speed (Ask1 at 1 m/s: 0.176 against 0.080 m/s tracking error), as they then have to catch up with the body
// from rest. Heights are those of the world points (lift-off spot, foothold) below the desired base at this step, so
// that the foot meets the terrain where it will stand.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "policies/builtin/terrain_perception.h"
#include "policies/builtin/trot_params.h"
#include "policies/terrain_query.h"

namespace locobench::policies::builtin {

// What the swing needs of this control step, in H.
struct SwingStep {
  const TerrainQuery* terrain = nullptr;
  GroundPlane ground;                              // the reference ground (gaps are judged against it)
  double foot_z_offset_m = 0.0;                    // foot-centre target z = SurfaceZ_H + this (desired base, foot radius)
  double foot_radius_m = 0.0;
  // The body's velocity and yaw rate as estimated (not as commanded: on a steep flight the body is slower than its
  // stance feet push, and a landing predicted at the commanded speed falls short of its foothold) [m/s], [rad/s].
  Eigen::Vector2d v_body = Eigen::Vector2d::Zero();
  double yaw_rate_radps = 0.0;
  double dt_s = 0.0;
  double swing_duration_s = 0.0;
};

struct SwingTarget {
  Eigen::Vector3d p_H = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_H = Eigen::Vector3d::Zero();
};

// Velocity in H of a point fixed in the world at p (xy in H) while the body moves at v and turns at ω: −(v + ω ẑ × p).
Eigen::Vector2d WorldPointVelocity_H(const Eigen::Vector2d& v, double yaw_rate, const Eigen::Vector2d& p);

class PerceptiveSwing {
 public:
  // At the first swing step: the foot is at p_foot_H (measured, not its stance target: a stance foot lags its target
  // when the legs push hard, and a swing from the target would first pull it back along the tread).
  void LiftOff(const Eigen::Vector2d& p_foot_H);
  // The target at swing progress tau ∈ [0, 1] for the Raibert touchdown xy_td (in H at touchdown); `progress` is the
  // clock's progress of this swing, which decides whether the foothold may still change. p_foot_H: where the foot is
  // (measured, xy in H), for PerceptionParams::swing_floor_m.
  SwingTarget Step(const SwingStep& step, const PerceptionParams& params, const Eigen::Vector2d& xy_td, double progress,
                   double tau, const Eigen::Vector2d& p_foot_H);
  // The foothold this swing aims at, in H as of its last Step; nullopt before its first Step.
  std::optional<Eigen::Vector2d> foothold_H() const {
    return searched_ ? std::optional<Eigen::Vector2d>(foothold_H_) : std::nullopt;
  }

 private:
  Eigen::Vector2d liftoff_H_ = Eigen::Vector2d::Zero();       // start of the trajectory, fixed in H
  Eigen::Vector2d liftoff_spot_H_ = Eigen::Vector2d::Zero();  // the same spot, fixed in the world
  Eigen::Vector2d foothold_offset_H_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d foothold_H_ = Eigen::Vector2d::Zero();
  bool searched_ = false;
};

}  // namespace locobench::policies::builtin
