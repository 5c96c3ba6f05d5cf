#include "terrains/height_scan.h"

#include <algorithm>
#include <cmath>

namespace locobench::terrains {

const std::array<Eigen::Vector2d, kHeightScanPoints>& HeightScanPoints_B() {
  static const std::array<Eigen::Vector2d, kHeightScanPoints> points = [] {
    std::array<Eigen::Vector2d, kHeightScanPoints> p;
    for (int ix = 0; ix < kHeightScanNx; ++ix)
      for (int iy = 0; iy < kHeightScanNy; ++iy)
        // Integer offsets times the spacing: exactly the decimal grid −0.8, −0.7, ... up to rounding of one product.
        p[ix * kHeightScanNy + iy] = kHeightScanSpacing_m * Eigen::Vector2d(ix - kHeightScanNx / 2, iy - kHeightScanNy / 2);
    return p;
  }();
  return points;
}

std::array<Eigen::Vector2d, kHeightScanPoints> HeightScanPoints_W(const Eigen::Vector2d& p_W_base_m, double yaw_rad) {
  const double c = std::cos(yaw_rad);
  const double s = std::sin(yaw_rad);
  std::array<Eigen::Vector2d, kHeightScanPoints> out;
  const auto& points_B = HeightScanPoints_B();
  for (int k = 0; k < kHeightScanPoints; ++k) {
    const Eigen::Vector2d& p = points_B[k];
    out[k] = p_W_base_m + Eigen::Vector2d(c * p.x() - s * p.y(), s * p.x() + c * p.y());
  }
  return out;
}

std::array<double, kHeightScanPoints> ScanHeights(const Heightfield& hf, const Eigen::Vector2d& p_W_base_m,
                                                  double yaw_rad) {
  const auto points_W = HeightScanPoints_W(p_W_base_m, yaw_rad);
  std::array<double, kHeightScanPoints> heights;
  for (int k = 0; k < kHeightScanPoints; ++k) heights[k] = hf.HeightAt(points_W[k].x(), points_W[k].y());
  return heights;
}

double ScaledHeight(double base_z_m, double height_m) {
  return std::clamp(base_z_m - kHeightScanOffset_m - height_m, -1.0, 1.0) * kHeightScanScale;
}

std::array<double, kHeightScanPoints> ScaledHeightScan(const std::array<double, kHeightScanPoints>& heights_m,
                                                       double base_z_m) {
  std::array<double, kHeightScanPoints> out;
  for (int k = 0; k < kHeightScanPoints; ++k) out[k] = ScaledHeight(base_z_m, heights_m[k]);
  return out;
}

}  // namespace locobench::terrains
