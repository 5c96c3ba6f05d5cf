// TerrainQuery: terrain heights below the base, in its yaw frame, from a constructed heightfield.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "policies/terrain_query.h"
#include "terrains/heightfield.h"

namespace locobench::policies {
namespace {

TEST(TerrainQuery, HeightsAreRelativeToTheBaseInItsYawFrame) {
  // A 0.15 m step at world x = 0.2 on a 2 × 1 m field of 0.01 m cells.
  const int nx = 201, ny = 101;
  std::vector<double> heights(static_cast<size_t>(nx * ny));
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) heights[static_cast<size_t>(iy * nx + ix)] = -1.0 + 0.01 * ix >= 0.2 - 1e-9 ? 0.15 : 0.0;
  }
  const terrains::Heightfield step(nx, ny, 0.01, Eigen::Vector2d(-1.0, -0.5), heights);
  const double base_z = 0.3;
  const TerrainQuery level(&step, Eigen::Vector3d(0.0, 0.0, base_z), 0.0);
  EXPECT_TRUE(level.available());
  EXPECT_NEAR(level.SurfaceZ_H({0.0, 0.0}), -base_z, 1e-12);
  EXPECT_NEAR(level.SurfaceZ_H({0.3, 0.0}), 0.15 - base_z, 1e-12);
  // Facing +y (yaw 90°): H's −y is world +x, so the step lies to the robot's right.
  const TerrainQuery turned(&step, Eigen::Vector3d(0.0, 0.0, base_z), M_PI / 2.0);
  EXPECT_NEAR(turned.SurfaceZ_H({0.0, -0.3}), 0.15 - base_z, 1e-12);
  EXPECT_NEAR(turned.SurfaceZ_H({0.3, 0.0}), -base_z, 1e-12);
  // The base elsewhere: the query moves with it.
  const TerrainQuery moved(&step, Eigen::Vector3d(0.25, 0.1, base_z), 0.0);
  EXPECT_NEAR(moved.SurfaceZ_H({-0.1, 0.0}), -base_z, 1e-12);
  EXPECT_NEAR(moved.SurfaceZ_H({0.0, 0.0}), 0.15 - base_z, 1e-12);
  // Flat ground (no heightfield) is world z = 0; a query nobody filled is not available.
  EXPECT_NEAR(TerrainQuery(nullptr, Eigen::Vector3d(1.0, 2.0, base_z), 0.3).SurfaceZ_H({0.5, 0.5}), -base_z, 1e-12);
  EXPECT_FALSE(TerrainQuery().available());
}

}  // namespace
}  // namespace locobench::policies
