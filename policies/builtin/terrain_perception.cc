#include "policies/builtin/terrain_perception.h"

#include <algorithm>
#include <Eigen/QR>
#include <cmath>
#include <numbers>
#include <vector>

#include "common/error.h"

namespace locobench::policies::builtin {
namespace {

// Largest |z − z(p)| over two rings of 8 points at radius r and r/2 about p.
double Unevenness(const TerrainQuery& terrain, const Eigen::Vector2d& p, double z_p, double r) {
  double worst = 0.0;
  for (int k = 0; k < 8; ++k) {
    const double angle = k * std::numbers::pi / 4.0;
    const Eigen::Vector2d u(std::cos(angle), std::sin(angle));
    worst = std::max(worst, std::abs(terrain.SurfaceZ_H(p + r * u) - z_p));
    worst = std::max(worst, std::abs(terrain.SurfaceZ_H(p + 0.5 * r * u) - z_p));
  }
  return worst;
}

}  // namespace

double SupportZ_H(const TerrainQuery& terrain, const Eigen::Vector2d& p_H, double foot_radius_m) {
  double highest = terrain.SurfaceZ_H(p_H);
  for (int k = 0; k < 8; ++k) {
    const double angle = k * std::numbers::pi / 4.0;
    highest = std::max(highest, terrain.SurfaceZ_H(p_H + foot_radius_m * Eigen::Vector2d(std::cos(angle), std::sin(angle))));
  }
  return highest;
}

Foothold EvaluateFoothold(const TerrainQuery& terrain, const Eigen::Vector2d& p_H, double reference_z_H,
                          const FootholdSearchParams& params) {
  const double z = terrain.SurfaceZ_H(p_H);
  const double drop = reference_z_H - z;
  // A hole deeper than max_drop_m counts by its depth, so that without any clear candidate the shallowest wins.
  if (drop > params.max_drop_m) return {p_H, false, drop};
  const double unevenness = Unevenness(terrain, p_H, z, params.edge_margin_m);
  return {p_H, unevenness <= params.max_edge_step_m, unevenness};
}

Foothold SearchFoothold(const TerrainQuery& terrain, const Eigen::Vector2d& nominal_H, double reference_z_H,
                        const FootholdSearchParams& params) {
  LOCO_DEMAND(params.grid_m > 0.0, "foothold search grid must be positive");
  // Candidate offsets on the grid, nearest first; the grid order breaks ties, so the choice is deterministic.
  const int n = static_cast<int>(std::floor(params.search_radius_m / params.grid_m + 1e-9));
  std::vector<Eigen::Vector2d> offsets;
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      const Eigen::Vector2d d(i * params.grid_m, j * params.grid_m);
      if (d.norm() <= params.search_radius_m + 1e-9) offsets.push_back(d);
    }
  }
  std::stable_sort(offsets.begin(), offsets.end(),
                   [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.squaredNorm() < b.squaredNorm(); });

  Foothold least_uneven{nominal_H, false, INFINITY};
  for (const Eigen::Vector2d& d : offsets) {
    const Foothold candidate = EvaluateFoothold(terrain, nominal_H + d, reference_z_H, params);
    if (candidate.clear) return candidate;
    if (candidate.unevenness_m < least_uneven.unevenness_m) least_uneven = candidate;
  }
  return least_uneven;
}

double HighestOnPath(const TerrainQuery& terrain, const Eigen::Vector2d& a_H, const Eigen::Vector2d& b_H,
                     double half_width_m, double step_m) {
  LOCO_DEMAND(step_m > 0.0, "path sampling step must be positive");
  const Eigen::Vector2d ab = b_H - a_H;
  const double length = ab.norm();
  const Eigen::Vector2d along = length > 1e-9 ? Eigen::Vector2d(ab / length) : Eigen::Vector2d::UnitX();
  const Eigen::Vector2d across(-along.y(), along.x());
  const Eigen::Vector2d start = a_H - half_width_m * along;
  const double total = length + 2.0 * half_width_m;
  const int samples = std::max(1, static_cast<int>(std::ceil(total / step_m)));
  double highest = -INFINITY;
  for (int k = 0; k <= samples; ++k) {
    const Eigen::Vector2d p = start + (total * k / samples) * along;
    highest = std::max({highest, terrain.SurfaceZ_H(p), terrain.SurfaceZ_H(p + half_width_m * across),
                        terrain.SurfaceZ_H(p - half_width_m * across)});
  }
  return highest;
}

double SwingApexZ(const TerrainQuery& terrain, const Eigen::Vector3d& a_H, const Eigen::Vector3d& b_H,
                  double foot_radius_m, double clearance_m, double min_lift_m, double z_offset_m) {
  const double highest = HighestOnPath(terrain, a_H.head<2>(), b_H.head<2>(), foot_radius_m);
  return std::max(highest + z_offset_m + foot_radius_m + clearance_m, std::max(a_H.z(), b_H.z()) + min_lift_m);
}

GroundPlane FitGroundPlane(const TerrainQuery& terrain, const Eigen::Vector2d& centre_H, double length_m,
                           double width_m, int nx, int ny) {
  LOCO_DEMAND(nx >= 2 && ny >= 2, "ground plane needs at least 2 x 2 samples");
  // On a grid symmetric about the centre the least-squares normal equations decouple: z0 is the mean and each slope
  // is Σ u z / Σ u² along its axis.
  double sum_z = 0.0, sum_xz = 0.0, sum_yz = 0.0, sum_xx = 0.0, sum_yy = 0.0;
  for (int i = 0; i < nx; ++i) {
    const double u = length_m * (static_cast<double>(i) / (nx - 1) - 0.5);
    for (int j = 0; j < ny; ++j) {
      const double w = width_m * (static_cast<double>(j) / (ny - 1) - 0.5);
      const double z = terrain.SurfaceZ_H(centre_H + Eigen::Vector2d(u, w));
      sum_z += z;
      sum_xz += u * z;
      sum_yz += w * z;
      sum_xx += u * u;
      sum_yy += w * w;
    }
  }
  GroundPlane plane;
  plane.centre_H = centre_H;
  plane.z0 = sum_z / (nx * ny);
  plane.slope = Eigen::Vector2d(sum_xx > 0.0 ? sum_xz / sum_xx : 0.0, sum_yy > 0.0 ? sum_yz / sum_yy : 0.0);
  return plane;
}

GroundPlane FitSupportPlane(const TerrainQuery& terrain, const std::array<Eigen::Vector2d, 4>& p_H,
                            double foot_radius_m) {
  GroundPlane plane;
  for (const Eigen::Vector2d& p : p_H) plane.centre_H += p / 4.0;
  Eigen::Matrix<double, 4, 3> A;
  Eigen::Vector4d z;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d d = p_H[static_cast<size_t>(i)] - plane.centre_H;
    A.row(i) << 1.0, d.x(), d.y();
    z[i] = SupportZ_H(terrain, p_H[static_cast<size_t>(i)], foot_radius_m);
  }
  const Eigen::Vector3d fit = A.colPivHouseholderQr().solve(z);
  plane.z0 = fit[0];
  plane.slope = fit.tail<2>();
  return plane;
}

}  // namespace locobench::policies::builtin
