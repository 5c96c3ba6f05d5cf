// What builtin:trot's perceptive mode reads from the terrain (TerrainQuery, privileged): footholds searched around
// the Raibert target, the highest terrain along a swing path, and a ground plane under the support polygon. Pure
// functions of the terrain; all points and heights in the yaw-aligned base frame H (TerrainQuery), in metres.
#pragma once

#include <Eigen/Core>
#include <array>

#include "policies/terrain_query.h"

namespace locobench::policies::builtin {

struct FootholdSearchParams {
  double search_radius_m = 0.10;  // candidates within this distance of the nominal target
  double grid_m = 0.02;           // candidate spacing
  // A foothold is clear when the terrain within edge_margin_m of it (two rings of 8 points, at the margin and half of
  // it) differs from the height at the foothold by at most max_edge_step_m: not on or next to a riser or a gap's edge.
  double edge_margin_m = 0.05;
  double max_edge_step_m = 0.02;
  // A foothold more than this below the reference ground is a gap or a hole, never clear.
  double max_drop_m = 0.30;
};

struct Foothold {
  Eigen::Vector2d p_H = Eigen::Vector2d::Zero();
  bool clear = false;        // false: no clear candidate in the search radius; p_H is the least uneven one
  double unevenness_m = 0.0;  // largest height difference within edge_margin_m of p_H
};

// Highest terrain z under a foot sphere of radius foot_radius_m centred above p_H (its centre and 8 points on its
// rim): where the sphere rests, also on a step's nose.
double SupportZ_H(const TerrainQuery& terrain, const Eigen::Vector2d& p_H, double foot_radius_m);

// Whether p_H is clear (the same test as the search's, for one point).
Foothold EvaluateFoothold(const TerrainQuery& terrain, const Eigen::Vector2d& p_H, double reference_z_H,
                          const FootholdSearchParams& params);

// The clear candidate nearest to nominal_H (ties: the first of a fixed order, so the result is deterministic);
// without one, the least uneven candidate (clear false). reference_z_H: the ground height a foothold is compared with
// for max_drop_m.
Foothold SearchFoothold(const TerrainQuery& terrain, const Eigen::Vector2d& nominal_H, double reference_z_H,
                        const FootholdSearchParams& params);

// Highest terrain z along the segment from a_H to b_H, extended by half_width_m beyond both ends and sampled every
// step_m on the centre line and at ±half_width_m beside it: what a foot sphere of that radius passes over.
double HighestOnPath(const TerrainQuery& terrain, const Eigen::Vector2d& a_H, const Eigen::Vector2d& b_H,
                     double half_width_m, double step_m = 0.01);

// Apex z of a swing between the foot centres a_H and b_H of a foot sphere of radius foot_radius_m: its bottom
// clearance_m above the highest terrain along the path (HighestOnPath), its centre min_lift_m above the higher end.
// z_offset_m is added to the terrain's heights: the controller's targets are for the base at its desired height, not
// where it is.
double SwingApexZ(const TerrainQuery& terrain, const Eigen::Vector3d& a_H, const Eigen::Vector3d& b_H,
                  double foot_radius_m, double clearance_m, double min_lift_m, double z_offset_m = 0.0);

// Least-squares plane z = z0 + slope·(p − centre) through the terrain on a grid of nx × ny samples covering the
// rectangle length_m × width_m about centre_H (nx, ny ≥ 2).
struct GroundPlane {
  Eigen::Vector2d centre_H = Eigen::Vector2d::Zero();
  double z0 = 0.0;                                // height at the centre
  Eigen::Vector2d slope = Eigen::Vector2d::Zero();  // (∂z/∂x, ∂z/∂y) in H
  double ZAt(const Eigen::Vector2d& p_H) const { return z0 + slope.dot(p_H - centre_H); }
};
GroundPlane FitGroundPlane(const TerrainQuery& terrain, const Eigen::Vector2d& centre_H, double length_m,
                           double width_m, int nx = 9, int ny = 3);

// Least-squares plane through the support heights (SupportZ_H) at the four feet's points p_H (xy in H), centred at
// their mean: the ground the legs stand on and are about to stand on.
GroundPlane FitSupportPlane(const TerrainQuery& terrain, const std::array<Eigen::Vector2d, 4>& p_H,
                            double foot_radius_m);

}  // namespace locobench::policies::builtin
