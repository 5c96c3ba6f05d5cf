#include "policies/builtin/foot_placement.h"

#include <cmath>

#include "common/error.h"

namespace locobench::policies::builtin {
namespace {

bool IsFront(int foot) { return foot == 0 || foot == 1; }
bool IsLeft(int foot) { return foot == 0 || foot == 2; }

}  // namespace

double RaibertPhaseTerm(double remapped_phase) { return std::abs(1.0 - 2.0 * remapped_phase) - 0.5; }

Eigen::Vector2d NominalFootPosition(const StanceShape& stance, int foot) {
  LOCO_DEMAND(foot >= 0 && foot < kNumFeet, "foot index out of range");
  const double x = stance.x_offset_m + (IsFront(foot) ? 0.5 : -0.5) * stance.length_m;
  const double y = (IsLeft(foot) ? 0.5 : -0.5) * stance.width_m;
  return {x, y};
}

Eigen::Vector2d YawInducedFootVelocity(const StanceShape& stance, int foot, double yaw_rate_radps) {
  LOCO_DEMAND(foot >= 0 && foot < kNumFeet, "foot index out of range");
  // ω ẑ × (x_i, y_i) = (−ω y_i, ω x_i), about the stance centre.
  const double y_i = (IsLeft(foot) ? 0.5 : -0.5) * stance.width_m;
  const double x_i = (IsFront(foot) ? 0.5 : -0.5) * stance.length_m;
  return {-yaw_rate_radps * y_i, yaw_rate_radps * x_i};
}

Eigen::Vector2d RaibertOffset(const StanceShape& stance, int foot, const VelocityCommand& command, double frequency_hz,
                              double phase_term, double offset_gain) {
  LOCO_DEMAND(frequency_hz > 0.0, "gait frequency must be positive");
  const Eigen::Vector2d v_cmd(command.vx_mps, command.vy_mps);
  const Eigen::Vector2d v_yaw = YawInducedFootVelocity(stance, foot, command.yaw_rate_radps);
  return offset_gain * phase_term * (v_cmd + v_yaw) / frequency_hz;
}

std::array<Eigen::Vector2d, kNumFeet> RaibertFootTargets(const StanceShape& stance, const VelocityCommand& command,
                                                         double frequency_hz,
                                                         const std::array<double, kNumFeet>& remapped_phases,
                                                         double offset_gain) {
  std::array<Eigen::Vector2d, kNumFeet> out;
  for (int i = 0; i < kNumFeet; ++i) {
    const double phi = RaibertPhaseTerm(remapped_phases[static_cast<size_t>(i)]);
    out[static_cast<size_t>(i)] =
        NominalFootPosition(stance, i) + RaibertOffset(stance, i, command, frequency_hz, phi, offset_gain);
  }
  return out;
}

}  // namespace locobench::policies::builtin
