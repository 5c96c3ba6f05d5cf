#include "policies/builtin/swing_trajectory.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace locobench::policies::builtin {

double MinimumJerk(double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  return t * t * t * (10.0 + t * (-15.0 + 6.0 * t));
}

double MinimumJerkDerivative(double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  return 30.0 * t * t * (1.0 - t) * (1.0 - t);
}

Eigen::Vector3d SwingPosition(const Eigen::Vector3d& p_start, const Eigen::Vector3d& p_end, double swing_height_m,
                              double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  Eigen::Vector3d p = p_start + (p_end - p_start) * MinimumJerk(t);
  p.z() += swing_height_m * 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * t));
  return p;
}

Eigen::Vector3d SwingVelocity(const Eigen::Vector3d& p_start, const Eigen::Vector3d& p_end, double swing_height_m,
                              double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  Eigen::Vector3d v = (p_end - p_start) * MinimumJerkDerivative(t);
  v.z() += swing_height_m * std::numbers::pi * std::sin(2.0 * std::numbers::pi * t);
  return v;
}

namespace {

// Blend of a piece that runs over τ ∈ [begin, end]: s ∈ [0, 1] and ds/dτ.
double Piece(double tau, double begin, double end) { return MinimumJerk((tau - begin) / (end - begin)); }
double PieceRate(double tau, double begin, double end) {
  if (tau <= begin || tau >= end) return 0.0;
  return MinimumJerkDerivative((tau - begin) / (end - begin)) / (end - begin);
}

// Where each piece of a lift-first swing begins and ends, in τ.
struct LiftFirstPieces {
  double rise_end, descent_start, xy_start, xy_end;
};

LiftFirstPieces Pieces(double z_start, double z_end, double apex_z, const LiftFirstTiming& timing) {
  const double up = std::max(0.0, apex_z - z_start), down = std::max(0.0, apex_z - z_end);
  const double vertical = 1.0 - timing.apex_hold;
  const double share = up + down > 1e-9 ? up / (up + down) : 0.5;
  const double rise_end = std::clamp(vertical * share, timing.min_vertical, vertical - timing.min_vertical);
  const double descent_start = rise_end + timing.apex_hold;
  // x and y wait until the foot is half way up, and arrive before it is half way down.
  return {rise_end, descent_start, std::max(timing.xy_start, 0.5 * rise_end),
          std::min(timing.xy_end, 0.5 * (descent_start + 1.0))};
}

}  // namespace

Eigen::Vector3d LiftFirstSwingPosition(const Eigen::Vector3d& p_start, const Eigen::Vector3d& p_end, double apex_z,
                                       const LiftFirstTiming& timing, double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  const LiftFirstPieces k = Pieces(p_start.z(), p_end.z(), apex_z, timing);
  Eigen::Vector3d p;
  p.head<2>() = p_start.head<2>() + (p_end - p_start).head<2>() * Piece(t, k.xy_start, k.xy_end);
  p.z() = t < k.descent_start ? p_start.z() + (apex_z - p_start.z()) * Piece(t, 0.0, k.rise_end)
                              : apex_z + (p_end.z() - apex_z) * Piece(t, k.descent_start, 1.0);
  return p;
}

Eigen::Vector3d LiftFirstSwingVelocity(const Eigen::Vector3d& p_start, const Eigen::Vector3d& p_end, double apex_z,
                                       const LiftFirstTiming& timing, double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  const LiftFirstPieces k = Pieces(p_start.z(), p_end.z(), apex_z, timing);
  Eigen::Vector3d v;
  v.head<2>() = (p_end - p_start).head<2>() * PieceRate(t, k.xy_start, k.xy_end);
  v.z() = t < k.descent_start ? (apex_z - p_start.z()) * PieceRate(t, 0.0, k.rise_end)
                              : (p_end.z() - apex_z) * PieceRate(t, k.descent_start, 1.0);
  return v;
}

}  // namespace locobench::policies::builtin
