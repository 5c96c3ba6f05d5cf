// Physical bounds on a simulated robot's state: past them the numbers describe no robot any more and the episode ends
// as diverged, long before they overflow (docs/metrics.md, "Statuses and divergence", says why each bound is where it
// is).
//
// One length sets the robot's scale: L, its nominal base height (robot.json), about its leg length. The speed bound
// v_max is no robot's (the fastest legged machines run at 4–9 m/s; falling 127 m reaches it); a rate of v_max / L
// would move a point at the robot's own size faster than v_max, so it bounds the base's angular speed, and twice that
// every joint speed (legs whip faster than the base turns: 78 against 18 rad/s in healthy falls of Ask1). The base
// cannot rise more than 10 L above the terrain's highest point (a jump that high needs a take-off of √(20 g L), 7.9 m/s
// for Go1) nor sink more than L below its lowest point (only by passing through the ground).
#pragma once

#include <string>

#include "robots/robot_model.h"
#include "robots/robot_state.h"

namespace locobench::terrains {
class Heightfield;
}

namespace locobench::episodes {

inline constexpr double kMaxBaseSpeed_mps = 50.0;

struct DivergenceBounds {
  double base_speed_mps = kMaxBaseSpeed_mps;  // |v_WB|
  double base_rate_radps = 0.0;               // |ω_WB|
  double joint_speed_radps = 0.0;             // every |q̇_j|
  double height_above_terrain_m = 0.0;        // base z above the terrain's highest point
  double depth_below_terrain_m = 0.0;         // base z below the terrain's lowest point
};

// The bounds for `model`, scaled by its nominal base height.
DivergenceBounds BoundsFor(const robots::RobotModel& model);

// Empty while `state` is within the bounds; else what crossed which bound, e.g. "base speed 53.1 m/s > 50 m/s".
// `terrain` nullptr: the flat plane at z = 0.
std::string CheckDivergence(const DivergenceBounds& bounds, const robots::RobotModel& model,
                            const robots::RobotState& state, const terrains::Heightfield* terrain);

}  // namespace locobench::episodes
