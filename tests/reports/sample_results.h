// Synthetic inputs for the reports tests: a walking episode over stairs with known shape, and a small Results of a
// difficulty sweep (header only; each *_test.cc is its own executable).
#pragma once

#include <cmath>
#include <filesystem>
#include <string>

#include "metrics/episode_record.h"
#include "metrics/metric_registry.h"
#include "reports/aggregation.h"
#include "reports/results_model.h"
#include "tests/temp_dir.h"

namespace locobench::reports::testing {

// Stairs along x: 0.3 m treads, `riser_m` risers, starting at x = 1 m.
inline double StairHeightM(double x_m, double riser_m) {
  return x_m < 1.0 ? 0.0 : riser_m * (1.0 + std::floor((x_m - 1.0) / 0.3));
}

// 10 s of a trot at 0.5 m/s then (from 6 s) a left turn at 0.4 rad/s, over stairs; control at 50 Hz.
// Feet swing in diagonal pairs at 2 Hz with 0.08 m sine arcs over the terrain under them.
inline metrics::EpisodeRecord MakeWalkingRecord(double riser_m = 0.05, double duration_s = 10.0) {
  metrics::EpisodeRecord r;
  r.robot = "go1";
  r.control_dt_s = 0.02;
  r.episode_length_s = 10.0;
  r.total_mass_kg = 12.8;
  r.settle_window_s = 1.0;
  r.nominal_base_height_m = 0.3;
  r.foot_radius_m = {0.02, 0.02, 0.02, 0.02};
  r.effort_limit = Eigen::VectorXd::Constant(12, 23.7);
  r.joint_lower = Eigen::VectorXd::Constant(12, -1.5);
  r.joint_upper = Eigen::VectorXd::Constant(12, 1.5);
  for (const char* leg : {"FL", "FR", "RL", "RR"}) {
    for (const char* j : {"_hip", "_thigh", "_calf"}) r.joint_names.push_back(std::string(leg) + j);
  }
  r.command_change_times_s = {6.0};
  const std::array<Eigen::Vector2d, 4> offsets_B{Eigen::Vector2d(0.19, 0.13), Eigen::Vector2d(0.19, -0.13),
                                                 Eigen::Vector2d(-0.19, 0.13), Eigen::Vector2d(-0.19, -0.13)};
  const std::array<double, 4> phase_offset{0.0, 0.5, 0.5, 0.0};  // trot: FL+RR, FR+RL
  Eigen::Vector2d p_xy(0.0, 0.0);
  double yaw = 0.0;
  const int n = static_cast<int>(std::lround(duration_s / r.control_dt_s));
  for (int i = 0; i < n; ++i) {
    metrics::EpisodeSample s;
    const double t = (i + 1) * r.control_dt_s;
    s.state.time_s = t;
    const bool turning = t >= 6.0 - 1e-9;
    s.command = turning ? VelocityCommand{0.3, 0.0, 0.4} : VelocityCommand{0.5, 0.0, 0.0};
    s.command_segment = turning ? 1 : 0;
    // Measured: lags the command for 0.5 s after each change, with a 2 Hz sway.
    const double since = turning ? t - 6.0 : t;
    const double ramp = std::min(1.0, since / 0.5);
    const double vx = s.command.vx_mps * ramp * 0.95 + 0.03 * std::sin(2 * M_PI * 2 * t);
    const double vy = 0.04 * std::sin(2 * M_PI * 2 * t + 0.5);
    const double wz = s.command.yaw_rate_radps * ramp * 0.9 + 0.05 * std::sin(2 * M_PI * 2 * t);
    yaw += wz * r.control_dt_s;
    const Eigen::Rotation2Dd R(yaw);
    const Eigen::Vector2d v_W = R * Eigen::Vector2d(vx, vy);
    p_xy += v_W * r.control_dt_s;
    const double ground = StairHeightM(p_xy.x(), riser_m);
    s.state.R_WB = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(0.03 * std::sin(2 * M_PI * 2 * t), Eigen::Vector3d::UnitX());
    s.state.p_WB = Eigen::Vector3d(p_xy.x(), p_xy.y(), ground + 0.3 + 0.01 * std::sin(2 * M_PI * 4 * t));
    s.state.v_WB_W = Eigen::Vector3d(v_W.x(), v_W.y(), 0.0);
    s.state.w_WB_W = Eigen::Vector3d(0.0, 0.0, wz);
    s.state.q = Eigen::VectorXd::Constant(12, 0.3);
    s.state.qd = Eigen::VectorXd::Constant(12, 1.0) * std::sin(2 * M_PI * 2 * t);
    s.state.tau = Eigen::VectorXd::Constant(12, 8.0) * std::cos(2 * M_PI * 2 * t);
    s.terrain_height_under_base_m = ground;
    for (size_t f = 0; f < 4; ++f) {
      const Eigen::Vector2d foot_xy = p_xy + R * offsets_B[f];
      const double under = StairHeightM(foot_xy.x(), riser_m);
      const double phase = std::fmod(2.0 * t + phase_offset[f], 1.0);  // [0, 1): stance below 0.5
      const bool stance = phase < 0.5;
      const double lift = stance ? 0.0 : 0.08 * std::sin(M_PI * (phase - 0.5) / 0.5);
      s.state.p_WF[f] = Eigen::Vector3d(foot_xy.x(), foot_xy.y(), under + 0.02 + lift);
      s.state.v_WF[f] = stance ? Eigen::Vector3d(0.01, 0.0, 0.0) : Eigen::Vector3d(1.0, 0.0, 0.2);
      s.state.foot_normal_force_N[f] = stance ? 60.0 : 0.0;
      s.terrain_height_under_foot_m[f] = under;
      s.sole_ground_height_m[f] = under;
      s.desired_contact[f] = stance ? 1.0 : 0.0;
    }
    r.samples.push_back(s);
  }
  return r;
}

inline Command ForwardCommand() { return Command{"forward_then_turn", {{0.0, {0.5, 0.0, 0.0}}, {6.0, {0.3, 0.0, 0.4}}}}; }

// go1 × builtin:trot on stairs at difficulties 0, 0.5, 1 with 4 seeds each: 4/4, 2/4 and 0/4 successes (the failures
// fall), plus one diverged and one error episode at difficulty 1.
inline Results MakeSweepResults() {
  Results res;
  res.context.locobench_version = "0.1.0";
  res.context.git_commit = "0123456789abcdef0123456789abcdef01234567";
  res.context.build_type = "Release";
  res.context.bullet_version = "3.24";
  res.context.host = "testhost";
  res.context.cpu = "Test CPU (2 cores)";
  res.context.created_utc = "2026-12-13T14:00:00Z";
  res.context.jobs = 2;
  res.context.suite = {{"name", "sweep"}, {"episode_length_s", 10.0}, {"seeds", {1, 2, 3, 4}}};
  res.context.seeds = {1, 2, 3, 4};
  const metrics::MetricRegistry registry = metrics::MakeDefaultMetricRegistry();
  for (double difficulty : {0.0, 0.5, 1.0}) {
    const int falls = difficulty == 0.0 ? 0 : difficulty == 0.5 ? 2 : 4;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      metrics::EpisodeRecord rec = MakeWalkingRecord(0.02 + 0.15 * difficulty);
      if (static_cast<int>(seed) <= falls) {
        rec.samples.resize(static_cast<size_t>(150 + 20 * seed));  // falls at 3.4 s, 3.8 s, …
        rec.termination = metrics::Termination::kContact;
        rec.termination_time_s = rec.samples.back().state.time_s;
        rec.termination_detail = "FL_thigh touched the ground";
      }
      EpisodeRow e;
      e.id = "go1/builtin:trot/stairs/" + std::to_string(difficulty).substr(0, 4) + "/seed" + std::to_string(seed);
      e.robot = "go1";
      e.policy = "builtin:trot";
      e.terrain_type = "stairs";
      e.difficulty = difficulty;
      e.command = ForwardCommand();
      e.seed = seed;
      e.status = StatusFromTermination(rec.termination);
      e.message = rec.termination_detail;
      e.metrics = registry.ComputeAll(rec);
      if (difficulty == 0.0 && seed == 1) e.trace = "traces/" + std::to_string(seed) + ".csv";
      res.episodes.push_back(std::move(e));
    }
  }
  EpisodeRow diverged = res.episodes.back();
  diverged.id += "-diverged";
  diverged.seed = 5;
  diverged.status = EpisodeStatus::kDiverged;
  diverged.message = "non-finite base state at t = 2.14 s";
  diverged.metrics["success"] = metrics::MetricValue::Of(0.0);
  diverged.metrics["mech_power_w"] = metrics::MetricValue{std::nan(""), ""};  // a raw NaN must still come out null
  diverged.metrics["torque_peak_nm"] = metrics::MetricValue{INFINITY, ""};
  res.episodes.push_back(diverged);
  EpisodeRow error = res.episodes.back();
  error.id += "-error";
  error.seed = 6;
  error.status = EpisodeStatus::kError;
  error.message = "policy file: obs: size 45, expected 48";
  error.metrics.clear();
  res.episodes.push_back(error);
  FillAggregatesAndThresholds(&res);
  return res;
}

// A fresh directory of this test's own (LOCOBENCH_KEEP_TEST_FILES=1 keeps it for inspection).
inline std::string TestOutputDir(const std::string& name) { return locobench::testing::UniqueTempDir(name).string(); }

}  // namespace locobench::reports::testing
