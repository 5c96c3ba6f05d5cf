// legged_gym's height scan (legged_robot_config.py measured_points_x/y, legged_robot.py _get_heights): 17 × 11 = 187 points on a 0.1 m grid, x −0.8..0.8 and y −0.5..0.5
// about the base, rotated by the base yaw only. Point k = ix·11 + iy (x outer, y inner: torch.meshgrid 'ij' order of
// legged_gym's _init_height_points). The observation value is clip(base_z − 0.5 − h, −1, 1) · 5.
//
// Heights come from Heightfield::HeightAt, the surface Bullet collides with. legged_gym itself reads the grid sample
// at the point (the minimum of three neighbours); on 0.1 m cells the two differ by at most one cell's rise.
#pragma once

#include <Eigen/Core>
#include <array>

#include "terrains/heightfield.h"

namespace locobench::terrains {

inline constexpr int kHeightScanNx = 17;
inline constexpr int kHeightScanNy = 11;
inline constexpr int kHeightScanPoints = kHeightScanNx * kHeightScanNy;  // 187
inline constexpr double kHeightScanSpacing_m = 0.1;
inline constexpr double kHeightScanOffset_m = 0.5;  // legged_gym subtracts 0.5 m from the base height
inline constexpr double kHeightScanScale = 5.0;     // obs_scales.height_measurements

// Scan points in the yaw-aligned base frame [m], in observation order.
const std::array<Eigen::Vector2d, kHeightScanPoints>& HeightScanPoints_B();

// World xy of the scan points for a base at p_W_base (xy) with heading yaw_rad.
std::array<Eigen::Vector2d, kHeightScanPoints> HeightScanPoints_W(const Eigen::Vector2d& p_W_base_m, double yaw_rad);

// Raw terrain heights at the scan points [m].
std::array<double, kHeightScanPoints> ScanHeights(const Heightfield& heightfield, const Eigen::Vector2d& p_W_base_m,
                                                  double yaw_rad);

// legged_gym's observation value of one height: clip(base_z − 0.5 − h, −1, 1) · 5.
double ScaledHeight(double base_z_m, double height_m);
std::array<double, kHeightScanPoints> ScaledHeightScan(const std::array<double, kHeightScanPoints>& heights_m,
                                                       double base_z_m);

}  // namespace locobench::terrains
