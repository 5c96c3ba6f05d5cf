// Discrete obstacles, stepping stones, gaps, pits and waves against their formulas.
#include <gtest/gtest.h>

#include <cmath>

#include "terrain_test_util.h"

namespace locobench::terrains {
namespace {

using testing::kDifficulties;
using testing::kQuantum_m;
using testing::Measure;

TEST(DiscreteObstacles, HeightIsFormulaForEveryDifficulty) {
  for (const double d : kDifficulties) {
    SCOPED_TRACE(d);
    const auto m = Measure("discrete_obstacles", d, 5);
    EXPECT_NEAR(m.Stat("obstacle_height_m"), 0.05 + 0.2 * d, kQuantum_m);
    // Only the four levels {−H, −H/2, H/2, H} and the ground.
    const double H = 0.05 + 0.2 * d;
    const double half = std::floor(0.5 * H / kQuantum_m + 1e-9) * kQuantum_m;
    for (const double h : m.heightfield.heights_m()) {
      const double a = std::abs(h);
      ASSERT_TRUE(a < 1e-12 || std::abs(a - H) < 1e-9 || std::abs(a - half) < 1e-9) << h;
    }
    EXPECT_DOUBLE_EQ(m.heightfield.HeightAt(1.4, -1.4), 0.0);  // platform
  }
}

TEST(SteppingStones, StoneSizeAndGapMatchFormula) {
  for (const double d : {0.0, 0.25, 0.5, 0.75}) {
    SCOPED_TRACE(d);
    const auto m = Measure("stepping_stones", d, 2);
    const double cell = m.heightfield.cell_size_m();
    EXPECT_NEAR(m.Stat("stone_size_m"), 1.5 * (1.05 - d), cell + 1e-9);
    EXPECT_NEAR(m.Stat("stone_gap_m"), d == 0.0 ? 0.05 : 0.1, cell + 1e-9);
    EXPECT_NEAR(m.Stat("hole_depth_m"), 10.0, 1e-9);
    EXPECT_DOUBLE_EQ(m.heightfield.HeightAt(1.9, 1.9), 0.0);  // 4 m platform
  }
}

TEST(SteppingStones, HardestNeedsFinerCells) {
  // 7.5 cm stones at d = 1: on 0.025 m cells they are three samples wide.
  TerrainSpec spec{"stepping_stones", 1.0, {}, 0, 0, 0.025, ""};
  const Heightfield hf = MakeTerrain(spec, 2);
  const auto stats = MeasureTerrain(hf, ResolveTerrain(spec));
  EXPECT_NEAR(*FindStatistic(stats, "stone_size_m"), 0.075, 0.025 + 1e-9);
  EXPECT_NEAR(*FindStatistic(stats, "stone_gap_m"), 0.1, 0.025 + 1e-9);
}

TEST(Gaps, WidthIsFormula) {
  for (const double d : kDifficulties) {
    SCOPED_TRACE(d);
    const auto m = Measure("gaps", d);
    EXPECT_NEAR(m.Stat("gap_width_m"), 1.0 * d, m.heightfield.cell_size_m() + 1e-9);
    if (d > 0) {
      EXPECT_NEAR(m.Stat("gap_depth_m"), 5.0, 1e-9);
    }
    EXPECT_DOUBLE_EQ(m.heightfield.HeightAt(0, 0), 0.0);
  }
}

TEST(Pits, DepthIsFormula) {
  for (const double d : kDifficulties) {
    SCOPED_TRACE(d);
    const auto m = Measure("pits", d);
    EXPECT_NEAR(m.Stat("pit_depth_m"), 1.0 * d, kQuantum_m);
    EXPECT_NEAR(m.heightfield.HeightAt(0, 0), -1.0 * d, kQuantum_m);
    EXPECT_DOUBLE_EQ(m.heightfield.HeightAt(2.5, 0), 0.0);
  }
}

TEST(Waves, AmplitudeIsFormula) {
  for (const double d : kDifficulties) {
    SCOPED_TRACE(d);
    const auto m = Measure("waves", d);
    EXPECT_NEAR(m.Stat("wave_amplitude_m"), 0.2 * d, kQuantum_m);
    EXPECT_NEAR(m.heightfield.HeightAt(0, 0), 0.2 * d, kQuantum_m);  // a crest under the spawn
  }
}

}  // namespace
}  // namespace locobench::terrains
