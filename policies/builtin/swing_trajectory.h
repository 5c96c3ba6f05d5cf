// Swing-foot trajectory from lift-off to touchdown: minimum-jerk (quintic) blend in x, y and in the baseline z, plus a
// raised-cosine lift of the swing height. Position, velocity and acceleration are continuous at both ends with zero
// velocity relative to the start/end points, so the foot leaves and meets the ground vertically-softly and the joint
// PD sees no step in its target.
#pragma once

#include <Eigen/Geometry>

namespace locobench::policies::builtin {

// s(τ) = 10τ³ − 15τ⁴ + 6τ⁵, τ clamped to [0, 1].
double MinimumJerk(double tau);
double MinimumJerkDerivative(double tau);  // ds/dτ

// Foot position at swing progress τ ∈ [0, 1]: p_start + (p_end − p_start)·s(τ) + ẑ·h·(1 − cos 2πτ)/2.
// Peak clearance h = swing_height_m above the straight blend, reached at τ = 0.5.
Eigen::Vector3d SwingPosition(const Eigen::Vector3d& p_start, const Eigen::Vector3d& p_end, double swing_height_m,
                              double tau);

// d p / d τ (multiply by dτ/dt = f / (1 − d) for a time derivative).
Eigen::Vector3d SwingVelocity(const Eigen::Vector3d& p_start, const Eigen::Vector3d& p_end, double swing_height_m,
                              double tau);

}  // namespace locobench::policies::builtin
