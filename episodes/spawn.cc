#include "episodes/spawn.h"

#include <algorithm>
#include <cmath>

#include "episodes/observe.h"
#include "robots/kinematics.h"
#include "terrains/heightfield.h"

namespace locobench::episodes {
namespace {

// Highest terrain point within `radius_m` of (x, y) (a 5 × 5 grid over the square), 0 on flat ground.
double HighestGroundNear(const terrains::Heightfield* terrain, double x_m, double y_m, double radius_m) {
  if (!terrain) return 0.0;
  double highest = terrain->HeightAt(x_m, y_m);
  for (int i = -2; i <= 2; ++i) {
    for (int j = -2; j <= 2; ++j) {
      highest = std::max(highest, terrain->HeightAt(x_m + 0.5 * i * radius_m, y_m + 0.5 * j * radius_m));
    }
  }
  return highest;
}

}  // namespace

sim::InitialState DrawInitialState(const robots::RobotModel& model, const terrains::Heightfield* terrain,
                                   const Eigen::Vector2d& spawn_xy_m, const InitialRandomisation& init, Rng* rng) {
  const robots::RobotConfig& config = model.config();
  sim::InitialState initial;
  const double yaw_rad = init.random_yaw ? rng->Uniform(-M_PI, M_PI) : 0.0;
  initial.R_WB = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
  const double x_m = spawn_xy_m.x() + rng->Uniform(-1.0, 1.0) * init.base_xy_noise_m;
  const double y_m = spawn_xy_m.y() + rng->Uniform(-1.0, 1.0) * init.base_xy_noise_m;
  initial.p_WB = Eigen::Vector3d(x_m, y_m, GroundHeight(terrain, x_m, y_m) + config.spawn_base_height_m);
  initial.q = config.default_q;
  for (int i = 0; i < model.nq(); ++i) initial.q[i] += rng->Uniform(-1.0, 1.0) * init.joint_noise_rad;
  LiftSpawnAboveTerrain(model, terrain, &initial);
  return initial;
}

void LiftSpawnAboveTerrain(const robots::RobotModel& model, const terrains::Heightfield* terrain,
                           sim::InitialState* initial) {
  if (!terrain) return;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = initial->R_WB.toRotationMatrix();
  X_WB.translation() = initial->p_WB;
  const std::vector<Eigen::Isometry3d> X_WL = robots::ComputeLinkPoses(model, X_WB, initial->q);
  const double ground_under_base_m = terrain->HeightAt(initial->p_WB.x(), initial->p_WB.y());
  double lift_m = 0.0;
  for (int foot = 0; foot < 4; ++foot) {
    const Eigen::Vector3d p_WF = robots::FramePose(model, X_WL, model.foot_frame(foot)).translation();
    const double highest_m = HighestGroundNear(terrain, p_WF.x(), p_WF.y(), 0.05);
    lift_m = std::max(lift_m, highest_m - ground_under_base_m);
  }
  initial->p_WB.z() += lift_m;
}

}  // namespace locobench::episodes
