#include "terrains/height_scan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "terrains/terrain_registry.h"

namespace locobench::terrains {
namespace {

TEST(HeightScan, LeggedGymPointLayout) {
  const auto& p = HeightScanPoints_B();
  ASSERT_EQ(p.size(), 187u);
  EXPECT_TRUE(p[0].isApprox(Eigen::Vector2d(-0.8, -0.5)));
  EXPECT_TRUE(p[1].isApprox(Eigen::Vector2d(-0.8, -0.4)));  // y is the inner index
  EXPECT_TRUE(p[11].isApprox(Eigen::Vector2d(-0.7, -0.5)));
  EXPECT_TRUE(p[93].isZero(1e-12));                          // the centre: ix 8, iy 5
  EXPECT_TRUE(p[186].isApprox(Eigen::Vector2d(0.8, 0.5)));
}

TEST(HeightScan, RotatesWithYawOnly) {
  const auto p = HeightScanPoints_W({1.0, 2.0}, std::numbers::pi / 2);
  // Base-frame (0.8, 0.5) → world (1 − 0.5, 2 + 0.8).
  EXPECT_NEAR(p[186].x(), 0.5, 1e-12);
  EXPECT_NEAR(p[186].y(), 2.8, 1e-12);
}

TEST(HeightScan, ReadsTheSlopeAndScalesLikeLeggedGym) {
  // On pyramid_slope_down at d = 1 the west face rises 0.4 m per m towards the centre.
  const Heightfield hf = MakeTerrain({"pyramid_slope_down", 1.0, {}, 0, 0, 0, ""}, 0);
  const auto h = ScanHeights(hf, {-3.0, 0.0}, 0.0);
  EXPECT_NEAR(h[93], 0.4, 1e-9);                 // 1 m from the border
  EXPECT_NEAR(h[186 - 5] - h[5], 0.4 * 1.6, 1e-9);  // x from −0.8 to 0.8 at y = 0
  const auto scaled = ScaledHeightScan(h, 0.4 + 0.3);
  EXPECT_NEAR(scaled[93], (0.7 - 0.5 - 0.4) * 5.0, 1e-9);
  EXPECT_EQ(ScaledHeight(10.0, 0.0), 5.0);  // clipped
  EXPECT_EQ(ScaledHeight(-10.0, 0.0), -5.0);
}

}  // namespace
}  // namespace locobench::terrains
