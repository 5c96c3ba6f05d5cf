// Mechanical power and cost of transport (walk-these-ways go1_gym_learn/eval_metrics/metrics.py).
// Sums over the N steady samples (settle_window.h), joints j in q order:
//   mech_power_w      = (1/N) Σ_i Σ_j |τ_j,i · q̇_j,i|                       [W]
//     Absolute value per joint: negative (braking) work is not recovered by the motors.
//   cost_of_transport = mech_power_w / (m g v̄)                              [-]
//     m = EpisodeRecord::total_mass_kg, g = EpisodeRecord::gravity_mps2 (the world's), v̄ = (1/N) Σ_i ‖(v_WB,x, v_WB,y)_i‖ mean horizontal base speed.
//     v̄ < 0.05 m/s: missing, "robot (nearly) stationary" (the ratio diverges); m ≤ 0: missing, "total mass unknown".
#pragma once

#include "metrics/episode_record.h"
#include "metrics/metric_value.h"

namespace locobench::metrics {

inline constexpr double kCotMinSpeedMps = 0.05;

MetricValue MechPowerW(const EpisodeRecord& record);
MetricValue CostOfTransport(const EpisodeRecord& record);

}  // namespace locobench::metrics
