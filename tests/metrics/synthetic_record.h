// Synthetic EpisodeRecords with known answers, shared by the metrics tests (header only: each *_test.cc is its own
// executable).
#pragma once

#include <cmath>

#include "metrics/episode_record.h"

namespace locobench::metrics::testing {

inline constexpr int kNq = 12;

// A robot moving at constant velocity v_W (world frame, yaw 0 unless yaw_rad is given) under a constant command,
// all feet on the ground, for duration_s at dt_s. Sample i has time (i + 1) dt.
inline EpisodeRecord MakeConstantRecord(double duration_s, double dt_s, const VelocityCommand& command,
                                        const Eigen::Vector3d& v_W, double yaw_rad = 0.0) {
  EpisodeRecord r;
  r.robot = "synthetic";
  r.control_dt_s = dt_s;
  r.episode_length_s = duration_s;
  r.total_mass_kg = 12.0;
  r.settle_window_s = 1.0;
  r.nominal_base_height_m = 0.3;
  r.effort_limit = Eigen::VectorXd::Constant(kNq, 20.0);
  r.joint_lower = Eigen::VectorXd::Constant(kNq, -1.0);
  r.joint_upper = Eigen::VectorXd::Constant(kNq, 1.0);
  const int n = static_cast<int>(std::lround(duration_s / dt_s));
  for (int i = 0; i < n; ++i) {
    EpisodeSample s;
    s.state.time_s = (i + 1) * dt_s;
    s.state.R_WB = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
    s.state.p_WB = Eigen::Vector3d(0.0, 0.0, 0.3) + v_W * s.state.time_s;
    s.state.v_WB_W = v_W;
    s.state.v_WB_B = s.state.R_WB.conjugate() * v_W;
    s.state.q = Eigen::VectorXd::Zero(kNq);
    s.state.qd = Eigen::VectorXd::Zero(kNq);
    s.state.tau = Eigen::VectorXd::Zero(kNq);
    for (size_t f = 0; f < 4; ++f) {
      s.state.p_WF[f] = s.state.p_WB + Eigen::Vector3d(0.0, 0.0, -0.28);
      s.state.foot_normal_force_N[f] = 30.0;
    }
    s.command = command;
    r.samples.push_back(s);
  }
  return r;
}

}  // namespace locobench::metrics::testing
