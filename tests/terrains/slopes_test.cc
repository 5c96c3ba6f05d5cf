#include "terrains/slopes.h"

#include <gtest/gtest.h>

#include "terrain_test_util.h"

namespace locobench::terrains {
namespace {

using testing::kDifficulties;
using testing::Measure;

void ExpectSlopeMatches(const std::string& type, double relative) {
  for (const double d : kDifficulties) {
    SCOPED_TRACE(type + " d=" + std::to_string(d));
    const auto m = Measure(type, d);
    const double slope = 0.4 * d;
    EXPECT_NEAR(m.Stat("slope"), slope, d == 0.0 ? 1e-3 : relative * slope);
  }
}

TEST(Slopes, PyramidUpWithinTwoPercent) { ExpectSlopeMatches("pyramid_slope_up", 0.02); }
TEST(Slopes, PyramidDownWithinTwoPercent) { ExpectSlopeMatches("pyramid_slope_down", 0.02); }
TEST(Slopes, RoughSlopeWithinTwoPercentAboveNoise) {
  // At d = 0.25 the 0.1 slope is buried in ±5 cm noise; require 2 % of the slope or 0.003, whichever is larger.
  for (const double d : kDifficulties) {
    SCOPED_TRACE(d);
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const auto m = Measure("rough_slope", d, seed);
      EXPECT_NEAR(m.Stat("slope"), 0.4 * d, std::max(0.02 * 0.4 * d, 0.003));
      EXPECT_GT(m.Stat("roughness_rms_m"), 0.015);
      EXPECT_LT(m.Stat("roughness_rms_m"), 0.035);
    }
  }
}

TEST(Slopes, UpHasItsPlatformAtTheBottom) {
  const auto up = Measure("pyramid_slope_up", 1.0);
  const auto down = Measure("pyramid_slope_down", 1.0);
  // Border at 0, platform 2.5 m in from the border: 0.4 × 2.5 = 1.0 m.
  EXPECT_NEAR(up.heightfield.HeightAt(0, 0), -1.0, 1e-9);
  EXPECT_NEAR(down.heightfield.HeightAt(0, 0), 1.0, 1e-9);
  EXPECT_NEAR(down.heightfield.HeightAt(1.4, -1.4), 1.0, 1e-9);
  EXPECT_NEAR(down.heightfield.HeightAt(-4.0, 0.3), 0.0, 1e-9);
  // Planar faces: the slope is the same on a diagonal line through a face.
  EXPECT_NEAR(down.heightfield.HeightAt(-3.0, 0.5) - down.heightfield.HeightAt(-3.5, 0.2), 0.4 * 0.5, 1e-9);
}

}  // namespace
}  // namespace locobench::terrains
