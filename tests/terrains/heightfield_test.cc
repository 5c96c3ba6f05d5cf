#include "terrains/heightfield.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace locobench::terrains {
namespace {

// 3 × 2 samples, 0.5 m cells, origin (1, 2): heights by index iy·nx + ix.
Heightfield Small() { return Heightfield(3, 2, 0.5, {1.0, 2.0}, {0.0, 1.0, 2.0, 3.0, 4.0, 8.0}); }

TEST(Heightfield, SamplesAndGeometry) {
  const Heightfield hf = Small();
  EXPECT_EQ(hf.at(2, 0), 2.0);
  EXPECT_EQ(hf.at(0, 1), 3.0);
  EXPECT_TRUE(hf.SamplePosition(2, 1).isApprox(Eigen::Vector2d(2.0, 2.5)));
  EXPECT_TRUE(hf.size_m().isApprox(Eigen::Vector2d(1.0, 0.5)));
  EXPECT_EQ(hf.min_height_m(), 0.0);
  EXPECT_EQ(hf.max_height_m(), 8.0);
}

TEST(Heightfield, HeightAtIsExactOnSamplesAndLinearOnPlanarCells) {
  const Heightfield hf = Small();
  for (int iy = 0; iy < 2; ++iy)
    for (int ix = 0; ix < 3; ++ix) {
      const auto p = hf.SamplePosition(ix, iy);
      EXPECT_DOUBLE_EQ(hf.HeightAt(p.x(), p.y()), hf.at(ix, iy));
    }
  // The first cell (0, 1, 3, 4) is planar: h = 2x' + 6y' in cell units → bilinear.
  EXPECT_NEAR(hf.HeightAt(1.25, 2.25), 0.5 * 1.0 + 0.5 * 3.0, 1e-12);
  EXPECT_NEAR(hf.HeightAt(1.1, 2.4), 0.2 * 1.0 + 0.8 * 3.0, 1e-12);
}

TEST(Heightfield, TwistedCellUsesBulletsDiagonal) {
  // The second cell has corners h00 = 1, h10 = 2, h01 = 4, h11 = 8 (twisted): split along (1,0)–(0,1).
  const Heightfield hf = Small();
  // On the diagonal both triangles agree: midpoint of h10 and h01.
  EXPECT_NEAR(hf.HeightAt(1.75, 2.25), 0.5 * (2.0 + 4.0), 1e-12);
  // Bilinear would give the corner mean 3.75 there.
  // Upper triangle near (1,1): u = v = 0.9 → h11 + 0.1(h01 − h11) + 0.1(h10 − h11).
  EXPECT_NEAR(hf.HeightAt(1.5 + 0.45, 2.0 + 0.45), 8.0 + 0.1 * (4.0 - 8.0) + 0.1 * (2.0 - 8.0), 1e-12);
}

TEST(Heightfield, ClampsOutsideTheGrid) {
  const Heightfield hf = Small();
  EXPECT_DOUBLE_EQ(hf.HeightAt(-10.0, -10.0), 0.0);
  EXPECT_DOUBLE_EQ(hf.HeightAt(10.0, 10.0), 8.0);
  EXPECT_DOUBLE_EQ(hf.HeightAt(1.5, 100.0), 4.0);
}

TEST(Heightfield, RejectsInconsistentData) {
  EXPECT_THROW(Heightfield(3, 2, 0.5, {0, 0}, {0.0, 1.0}), InternalError);
  EXPECT_THROW(Heightfield(1, 2, 0.5, {0, 0}, {0.0, 1.0}), InternalError);
  EXPECT_THROW(Heightfield(2, 2, 0.0, {0, 0}, {0.0, 1.0, 2.0, 3.0}), InternalError);
}

}  // namespace
}  // namespace locobench::terrains
