// Raibert-heuristic foot placement, as the seed paper's equations (2)–(4) (and walk-these-ways' reward) define it.
//
// All positions are in the yaw-aligned base frame H (origin at the base origin, x forward along the base heading,
// z up along world z), in metres, relative to the stance centre (x_offset, 0).
//
//   (2)  p_desired = p_norm + Δp
//   (3)  Δp_y = k·φ·(v_y^cmd + v_y^yaw)/f
//   (4)  Δp_x = k·φ·(v_x^cmd + v_x^yaw)/f
//
// Nominal stance (width W, length L):   FL (+L/2, +W/2)   FR (+L/2, −W/2)   RL (−L/2, +W/2)   RR (−L/2, −W/2).
//
// Yaw-induced velocity of foot i, v^yaw = ω_z ẑ × p_norm,i (a rigid rotation of the stance about the base):
//   v_x^yaw = −ω_z·y_i = ∓ω_z·W/2   (− for the left feet FL, RL; + for the right feet FR, RR)
//   v_y^yaw = +ω_z·x_i = ±ω_z·L/2   (+ for the front feet FL, FR; − for the rear feet RL, RR)
// The seed writes the magnitudes (ω_z W/2 for x, ω_z L/2 for y); walk-these-ways flips the y term for the rear feet and
// has no x term. The signs here are those of the kinematics, which both follow.
//
// Phase term φ = |1 − 2t'| − 0.5 with t' the (remapped) foot phase: +0.5 at touchdown, falling linearly through the
// stance to −0.5 at lift-off, rising back through the swing. The seed's equations use k = 1; walk-these-ways' code uses
// k = 0.5. With stance ratio d, the offset moves at −k·v/d during the stance, so k = d makes the desired stance foot
// stay still on the ground while the body moves at the commanded velocity (the neutral point of Raibert's heuristic:
// touchdown v·T_stance/2 ahead of the hip). The trot controller therefore uses k = d (= 0.5 for a trot, = WTW).
#pragma once

#include <Eigen/Geometry>
#include <array>

#include "policies/gait_clock.h"
#include "policies/policy.h"

namespace locobench::policies::builtin {

struct StanceShape {
  double width_m = 0.25;    // W: lateral distance between left and right feet [m]
  double length_m = 0.38;   // L: longitudinal distance between front and rear feet [m]
  double x_offset_m = 0.0;  // shift of the whole stance along x (centre of the stance relative to the base origin) [m]
};

// φ(t') = |1 − 2t'| − 0.5.
double RaibertPhaseTerm(double remapped_phase);

// p_norm,i.
Eigen::Vector2d NominalFootPosition(const StanceShape& stance, int foot);

// (v_x^yaw, v_y^yaw) of foot i for yaw rate ω_z [rad/s], with the per-foot signs documented above.
Eigen::Vector2d YawInducedFootVelocity(const StanceShape& stance, int foot, double yaw_rate_radps);

// Δp_i of equations (3)–(4) for phase term φ, gait frequency f [Hz] and offset gain k (1 in the seed).
Eigen::Vector2d RaibertOffset(const StanceShape& stance, int foot, const VelocityCommand& command, double frequency_hz,
                              double phase_term, double offset_gain = 1.0);

// p_desired of all four feet (equation (2)) for the given remapped phases.
std::array<Eigen::Vector2d, kNumFeet> RaibertFootTargets(const StanceShape& stance, const VelocityCommand& command,
                                                         double frequency_hz,
                                                         const std::array<double, kNumFeet>& remapped_phases,
                                                         double offset_gain = 1.0);

}  // namespace locobench::policies::builtin
