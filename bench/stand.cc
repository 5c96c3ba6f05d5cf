#include "bench/stand.h"

#include <algorithm>
#include <cmath>

#include "episodes/episode.h"
#include "policies/builtin/stand_policy.h"
#include "sim/pd_stability.h"
#include "terrains/heightfield.h"

namespace locobench::bench {

bool StandReport::stood() const {
  constexpr double kMaxTiltRad = 5.0 * M_PI / 180.0;
  const bool height_ok = std::abs(base_height_mean_m - nominal_base_height_m) <= 0.15 * nominal_base_height_m &&
                         std::abs(base_height_min_m - nominal_base_height_m) <= 0.15 * nominal_base_height_m;
  const bool feet_ok =
      std::all_of(final_foot_force_N.begin(), final_foot_force_N.end(), [](double f) { return f > 0.0; });
  return !diverged && !unstable() && ended_early.empty() && max_tilt_rad < kMaxTiltRad && height_ok && feet_ok &&
         other_links_in_contact.empty();
}

StandReport RunStand(const robots::RobotModel& model, const StandOptions& options,
                     const std::function<void(const robots::RobotState&)>& on_state) {
  const robots::RobotConfig& config = model.config();
  StandReport report;
  report.seconds = options.seconds;
  report.settle_s = options.settle_s;
  report.nominal_base_height_m = config.nominal_base_height_m;
  report.gravity_compensation = config.gravity_compensation;
  report.pd_stability_ratio = sim::PdStabilityMargins(model, config.kp, config.kd, options.world.dt_s).ratio;
  report.ground_height_m =
      options.terrain ? options.terrain->HeightAt(options.spawn_xy_m.x(), options.spawn_xy_m.y()) : 0.0;

  // builtin:stand at every physics step: the default pose under the robot's PD gains, with the weight feed-forward
  // when robot.json asks for it.
  policies::builtin::StandParams params;
  params.control_rate_hz = 1.0 / options.world.dt_s;
  params.gravity_feed_forward = config.gravity_compensation;
  policies::builtin::StandPolicy policy(model, params, options.world.gravity_mps2);
  episodes::EpisodeSetup setup;
  setup.robot = &model;
  setup.terrain = options.terrain;
  setup.spawn_xy_m = options.spawn_xy_m;
  setup.world = options.world;
  setup.length_s = options.seconds;
  setup.init.random_yaw = false;
  const metrics::EpisodeRecord record = episodes::RunEpisode(setup, policy);
  report.diverged = record.termination == metrics::Termination::kDiverged;
  if (record.termination != metrics::Termination::kNone) report.ended_early = record.termination_detail;
  report.simulated_s = record.samples.empty() ? 0.0 : record.samples.back().state.time_s;

  double height_sum = 0.0;
  int counted = 0;
  report.base_height_min_m = INFINITY;
  for (const metrics::EpisodeSample& sample : record.samples) {
    const robots::RobotState& s = sample.state;
    if (on_state) on_state(s);
    if (s.time_s < options.settle_s) continue;
    const double height_m = s.p_WB.z() - report.ground_height_m;
    report.base_height_min_m = std::min(report.base_height_min_m, height_m);
    height_sum += height_m;
    ++counted;
    report.base_height_final_m = height_m;
    report.max_tilt_rad = std::max(report.max_tilt_rad, s.tilt_rad());
    for (size_t foot = 0; foot < 4; ++foot) {
      if (s.foot_normal_force_N[foot] > 0.0) report.foot_contact_fraction[foot] += 1.0;
    }
    report.final_foot_force_N = s.foot_normal_force_N;
    for (int link : s.links_in_ground_contact) {
      const std::string& name = model.links()[static_cast<size_t>(link)].name;
      if (std::find(report.other_links_in_contact.begin(), report.other_links_in_contact.end(), name) ==
          report.other_links_in_contact.end()) {
        report.other_links_in_contact.push_back(name);
      }
    }
  }
  if (counted > 0) {
    report.base_height_mean_m = height_sum / counted;
    for (double& fraction : report.foot_contact_fraction) fraction /= counted;
  } else {
    report.base_height_min_m = report.base_height_mean_m = report.base_height_final_m = NAN;
  }
  return report;
}

}  // namespace locobench::bench
