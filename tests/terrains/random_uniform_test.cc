#include "terrains/random_uniform.h"

#include <gtest/gtest.h>

#include <cmath>

#include "terrain_test_util.h"

namespace locobench::terrains {
namespace {

using testing::kDifficulties;
using testing::kQuantum_m;
using testing::Measure;

TEST(RandomUniform, RmsMatchesTheDistributionForEveryDifficulty) {
  for (const double d : kDifficulties) {
    SCOPED_TRACE(d);
    const auto m = Measure("random_uniform", d, 7);
    const double amplitude_m = 0.02 + 0.08 * d;
    const double expected = ExpectedUniformNoiseRms(amplitude_m, 0.005, 0.2, 0.1);
    // 1681 random values: the sample RMS is within a few percent; quantisation adds up to q/√12.
    EXPECT_NEAR(m.Stat("roughness_rms_m"), expected, 0.08 * expected);
    EXPECT_GE(m.heightfield.min_height_m(), -amplitude_m - 1e-9);
    EXPECT_LE(m.heightfield.max_height_m(), amplitude_m + 1e-9);
    EXPECT_GT(m.heightfield.max_height_m() - m.heightfield.min_height_m(), 1.6 * amplitude_m);
  }
}

TEST(RandomUniform, HeightsAreOnTheVerticalQuantum) {
  const auto m = Measure("random_uniform", 0.5, 3);
  for (const double h : m.heightfield.heights_m()) EXPECT_NEAR(std::remainder(h, kQuantum_m), 0.0, 1e-12);
}

TEST(RandomUniform, RandomGridIsIndependentOfTheCellSize) {
  // The random grid is anchored at the tile corner: its nodes (every 0.2 m) agree on 0.1 m and 0.05 m cells.
  TerrainSpec coarse{"random_uniform", 0.5, {{"vertical_quantum_m", 0.0}}, 0, 0, 0.1, ""};
  TerrainSpec fine = coarse;
  fine.cell_size_m = 0.05;
  const Heightfield a = MakeTerrain(coarse, 11);
  const Heightfield b = MakeTerrain(fine, 11);
  for (double x = -4.0; x <= 4.0; x += 0.2)
    for (double y = -4.0; y <= 4.0; y += 0.2) ASSERT_NEAR(a.HeightAt(x, y), b.HeightAt(x, y), 1e-9);
}

TEST(RandomUniform, ExpectedRmsFormula) {
  // Two levels ±a: σ = a; 0.1 m cells on a 0.2 m grid average the weight factor (1 + 0.5)/2 = 0.75.
  EXPECT_NEAR(ExpectedUniformNoiseRms(0.05, 0.1, 0.2, 0.1), 0.05 * 0.75, 1e-12);
  EXPECT_NEAR(ExpectedUniformNoiseRms(0.05, 0.1, 0.2, 0.2), 0.05, 1e-12);
}

}  // namespace
}  // namespace locobench::terrains
