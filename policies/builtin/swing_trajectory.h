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

// A swing that lifts before it moves and moves before it lands (builtin:trot's perceptive mode, for steps and
// obstacles): z rises from p_start.z to apex_z, stays there for apex_hold of the swing, and descends to p_end.z; x
// and y move over τ ∈ [xy_start, xy_end], but not before the foot is half way up nor after it is half way down. The
// rise and the descent share the rest of the swing in proportion to their heights (each at least min_vertical), so
// that a step down is lowered as slowly as a step up is lifted. Each
// piece is a minimum-jerk blend: position and velocity are continuous, and the foot leaves and meets the ground with
// zero velocity relative to both end points.
struct LiftFirstTiming {
  double apex_hold = 0.3;
  double min_vertical = 0.15;
  double xy_start = 0.10;
  double xy_end = 0.90;
};
Eigen::Vector3d LiftFirstSwingPosition(const Eigen::Vector3d& p_start, const Eigen::Vector3d& p_end, double apex_z,
                                       const LiftFirstTiming& timing, double tau);
Eigen::Vector3d LiftFirstSwingVelocity(const Eigen::Vector3d& p_start, const Eigen::Vector3d& p_end, double apex_z,
                                       const LiftFirstTiming& timing, double tau);  // d p / d τ

}  // namespace locobench::policies::builtin
