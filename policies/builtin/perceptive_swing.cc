#include "policies/builtin/perceptive_swing.h"

#include <algorithm>

#include "common/error.h"
#include "policies/builtin/swing_trajectory.h"

namespace locobench::policies::builtin {

Eigen::Vector2d WorldPointVelocity_H(const Eigen::Vector2d& v, double yaw_rate, const Eigen::Vector2d& p) {
  return -(v + yaw_rate * Eigen::Vector2d(-p.y(), p.x()));
}

void PerceptiveSwing::LiftOff(const Eigen::Vector2d& p_foot_H) {
  liftoff_H_ = p_foot_H;
  liftoff_spot_H_ = p_foot_H;
  foothold_offset_H_.setZero();
  searched_ = false;
}

SwingTarget PerceptiveSwing::Step(const SwingStep& step, const PerceptionParams& params, const Eigen::Vector2d& xy_td,
                                  double progress, double tau, const Eigen::Vector2d& p_foot_H) {
  LOCO_DEMAND(step.terrain != nullptr && step.swing_duration_s > 0.0, "perceptive swing without terrain or duration");
  const TerrainQuery& terrain = *step.terrain;
  auto foot_z = [&](const Eigen::Vector2d& p) { return terrain.SurfaceZ_H(p) + step.foot_z_offset_m; };
  const Eigen::Vector2d& v = step.v_body;
  const double w = step.yaw_rate_radps;

  if (searched_) liftoff_spot_H_ += WorldPointVelocity_H(v, w, liftoff_spot_H_) * step.dt_s;
  // Where the Raibert target will be in the world when the foot lands, seen from today's H.
  const double time_left_s = (1.0 - tau) * step.swing_duration_s;
  const Eigen::Vector2d xy_land = xy_td - WorldPointVelocity_H(v, w, xy_td) * time_left_s;
  if (!searched_ || progress < params.foothold_freeze_progress) {
    const double reference_z = step.ground.ZAt(xy_land);
    const Foothold best = SearchFoothold(terrain, xy_land, reference_z, params.foothold);
    // Follow the best foothold as the target moves, but do not jump to the other side of an edge for a small gain:
    // that flips the swing between stepping up and not.
    const Eigen::Vector2d kept = xy_land + foothold_offset_H_;
    const bool keep = searched_ && (best.p_H - kept).norm() > params.foothold_hysteresis_m &&
                      EvaluateFoothold(terrain, kept, reference_z, params.foothold).clear &&
                      (kept - xy_land).norm() <= (best.p_H - xy_land).norm() + params.foothold_hysteresis_m;
    if (!keep) foothold_offset_H_ = best.p_H - xy_land;
    searched_ = true;
  }
  const Eigen::Vector2d foothold = xy_land + foothold_offset_H_;
  foothold_H_ = foothold;
  const Eigen::Vector3d lift_spot(liftoff_spot_H_.x(), liftoff_spot_H_.y(), foot_z(liftoff_spot_H_));
  const Eigen::Vector3d land_spot(foothold.x(), foothold.y(), foot_z(foothold));
  const double apex_z = SwingApexZ(terrain, lift_spot, land_spot, step.foot_radius_m, params.clearance_m,
                                   params.min_lift_m, step.foot_z_offset_m - step.foot_radius_m);

  const Eigen::Vector3d start(liftoff_H_.x(), liftoff_H_.y(), lift_spot.z());
  const Eigen::Vector3d end(xy_td.x() + foothold_offset_H_.x(), xy_td.y() + foothold_offset_H_.y(), land_spot.z());
  SwingTarget target{LiftFirstSwingPosition(start, end, apex_z, params.swing, tau),
                     LiftFirstSwingVelocity(start, end, apex_z, params.swing, tau) / step.swing_duration_s};
  if (params.swing_floor_m > 0.0) {
    const double floor_z =
        SupportZ_H(terrain, p_foot_H, step.foot_radius_m) + step.foot_z_offset_m + params.swing_floor_m;
    if (target.p_H.z() < floor_z) {
      target.p_H.z() = floor_z;
      target.v_H.z() = std::max(0.0, target.v_H.z());
    }
  }
  return target;
}

}  // namespace locobench::policies::builtin
