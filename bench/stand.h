// Holding a robot standing on flat ground (or a terrain): the `locobench robot stand` experiment.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "robots/robot_model.h"
#include "sim/world.h"

namespace locobench::terrains {
class Heightfield;
}

namespace locobench::bench {

struct StandOptions {
  double seconds = 10.0;
  double settle_s = 1.0;  // statistics start after this (the drop from spawn height)
  sim::WorldConfig world;
  const terrains::Heightfield* terrain = nullptr;  // nullptr: flat ground
  Eigen::Vector2d spawn_xy_m = Eigen::Vector2d::Zero();
};

struct StandReport {
  double seconds = 0.0;
  double settle_s = 0.0;
  double nominal_base_height_m = 0.0;
  double ground_height_m = 0.0;    // terrain height under the spawn point
  double base_height_min_m = 0.0;  // over t ≥ settle_s, above ground_height_m
  double base_height_mean_m = 0.0;
  double base_height_final_m = 0.0;
  double max_tilt_rad = 0.0;                                // over t ≥ settle_s
  std::array<double, 4> foot_contact_fraction{0, 0, 0, 0};  // share of steps after settle with contact force > 0
  std::array<double, 4> final_foot_force_N{0, 0, 0, 0};
  std::vector<std::string> other_links_in_contact;  // any time after settle
  bool diverged = false;     // the state went non-finite or past a physical bound (ended_early says which)
  std::string ended_early;   // why the run ended before `seconds` (a termination or a divergence), or empty
  double simulated_s = 0.0;  // how long it ran
  bool gravity_compensation = false;
  // The robot's PD gains against the explicit PD's stability limit at the physics step (sim/pd_stability.h): a stand
  // past it (≥ 1) may hold for a while, but the gains cannot be trusted.
  double pd_stability_ratio = 0.0;
  bool unstable() const { return pd_stability_ratio >= 1.0; }

  // The standing criteria: the whole time without a termination, tilt < 5°, base height within 15 % of nominal, all
  // four feet in contact at the end, no other link on the ground, no divergence, gains within the stability limit.
  bool stood() const;
};

// Spawns the robot at its spawn height in the default pose and holds that pose for options.seconds: builtin:stand
// through the episode engine at every physics step (the robot's PD gains, plus the weight feed-forward when robot.json
// sets gravity_compensation), ending early on robot.json's terminations. Each state of the run is passed to
// `on_state` if given (determinism tests record them).
StandReport RunStand(const robots::RobotModel& model, const StandOptions& options,
                     const std::function<void(const robots::RobotState&)>& on_state = {});

}  // namespace locobench::bench
