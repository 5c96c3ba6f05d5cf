#include "terrains/stairs.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "terrains/tile_grid.h"
#include "terrain_test_util.h"

namespace locobench::terrains {
namespace {

using testing::kDifficulties;
using testing::kQuantum_m;
using testing::Measure;

// Step height 0.05 + 0.18·d within one vertical quantum; every tread 0.31 m within one cell.
void ExpectStairsMatchFormula(const std::string& type, const std::string& prefix = "") {
  for (const double d : kDifficulties) {
    SCOPED_TRACE(type + " d=" + std::to_string(d));
    const auto m = Measure(type, d);
    const double cell = m.heightfield.cell_size_m();
    const double step_m = 0.05 + 0.18 * d;
    EXPECT_GE(m.Stat(prefix + "num_steps"), 4);
    EXPECT_NEAR(m.Stat(prefix + "step_height_min_m"), step_m, kQuantum_m);
    EXPECT_NEAR(m.Stat(prefix + "step_height_max_m"), step_m, kQuantum_m);
    EXPECT_NEAR(m.Stat(prefix + "tread_min_m"), 0.31, cell + 1e-9);
    EXPECT_NEAR(m.Stat(prefix + "tread_max_m"), 0.31, cell + 1e-9);
    // Risers are ramps of exactly one cell (a heightfield has no vertical faces).
    EXPECT_NEAR(m.Stat(prefix + "riser_ramp_m"), cell, 1e-12);
  }
}

TEST(Stairs, PyramidUpMatchesLeggedGymFormula) { ExpectStairsMatchFormula("pyramid_stairs_up"); }
TEST(Stairs, PyramidDownMatchesLeggedGymFormula) { ExpectStairsMatchFormula("pyramid_stairs_down"); }
TEST(Stairs, StraightMatchesFormulaBothFlights) {
  ExpectStairsMatchFormula("stairs_straight");
  ExpectStairsMatchFormula("stairs_straight", "down_");
}

TEST(Stairs, UpHasItsCentreAtTheBottomDownOnTop) {
  const auto up = Measure("pyramid_stairs_up", 0.5);
  const auto down = Measure("pyramid_stairs_down", 0.5);
  EXPECT_DOUBLE_EQ(up.heightfield.HeightAt(0, 0), up.heightfield.min_height_m());
  EXPECT_DOUBLE_EQ(down.heightfield.HeightAt(0, 0), down.heightfield.max_height_m());
  EXPECT_DOUBLE_EQ(up.heightfield.HeightAt(-3.99, 0), 0.0);
  // 8 m tile, 3 m platform, 0.31 m treads: floor(2.5 / 0.31) = 8 rings.
  EXPECT_NEAR(down.heightfield.max_height_m(), 8 * 0.14, 1e-9);
  // The central platform keeps at least 3 m: flat within ±1.5 m.
  EXPECT_DOUBLE_EQ(down.heightfield.HeightAt(1.45, 1.45), down.heightfield.max_height_m());
}

TEST(Stairs, MeanTreadIsExactOverAFlight) {
  // Riser positions are rounded from exact multiples of the tread, so errors do not accumulate.
  const auto m = Measure("stairs_straight", 0.72);  // 0.1796 m: the seed paper's 18 cm stairs
  const auto& hf = m.heightfield;
  int first = -1, last = -1;
  const int iy = hf.ny() / 2;
  for (int ix = 1; ix < hf.nx(); ++ix) {
    if (hf.at(ix, iy) > hf.at(ix - 1, iy)) {
      if (first < 0) first = ix;
      last = ix;
    }
  }
  ASSERT_GT(last, first);
  EXPECT_NEAR((last - first) * hf.cell_size_m(), 7 * 0.31, hf.cell_size_m());
  // 0.1796 m rounds to 0.180 for every riser (rounding the accumulated height instead would mix 0.175 and 0.180).
  EXPECT_NEAR(m.Stat("step_height_min_m"), 0.18, 1e-9);
  EXPECT_NEAR(m.Stat("step_height_max_m"), 0.18, 1e-9);
  EXPECT_NEAR(m.Stat("down_step_height_min_m"), 0.18, 1e-9);
  EXPECT_NEAR(m.heightfield.max_height_m(), 8 * 0.18, 1e-9);
}

TEST(Stairs, StraightStartsAheadOfTheSpawnAndIsDirectional) {
  TerrainSpec spec{"stairs_straight", 0.5, {}, 0, 0, 0, ""};
  const Heightfield hf = MakeTerrain(spec, 0);
  EXPECT_NEAR(hf.size_m().x(), 24.0, 1e-9);
  EXPECT_DOUBLE_EQ(hf.HeightAt(0.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(hf.HeightAt(0.95, 0.0), 0.0);
  EXPECT_NEAR(hf.HeightAt(1.05, 0.0), 0.14, 1e-9);
  EXPECT_NEAR(hf.max_height_m(), 8 * 0.14, 1e-9);
  EXPECT_DOUBLE_EQ(SpawnPoint(hf, hf.centre_m()).z(), 0.0);  // the first riser is 1 m ahead, outside the 2 × 2 m
  ASSERT_TRUE(ResolveTerrain(spec).goal_yaw_rad.has_value());
  EXPECT_EQ(*ResolveTerrain(spec).goal_yaw_rad, 0.0);
}

TEST(Stairs, StraightThatDoesNotFitNamesTheLength) {
  TerrainSpec spec{"stairs_straight", 0.5, {}, 8.0, 8.0, 0, ""};
  try {
    MakeTerrain(spec, 0);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "length_m");
  }
  spec.params["num_steps"] = 2.5;
  spec.length_m = 30;
  EXPECT_THROW(MakeTerrain(spec, 0), InputError);
}

TEST(Stairs, DirectStepHeightOverridesDifficulty) {
  const auto m = Measure("pyramid_stairs_up", 0.0, 1, {{"step_height_m", 0.18}});
  EXPECT_NEAR(m.Stat("step_height_m"), 0.18, 1e-9);
}

TEST(Stairs, CoarseCellsStillKeepTreadsWithinOneCell) {
  TerrainSpec spec{"pyramid_stairs_down", 1.0, {}, 0, 0, 0.1, ""};
  const Heightfield hf = MakeTerrain(spec, 0);
  const auto stats = MeasureTerrain(hf, ResolveTerrain(spec));
  EXPECT_NEAR(*FindStatistic(stats, "tread_min_m"), 0.31, 0.1 + 1e-9);
  EXPECT_NEAR(*FindStatistic(stats, "tread_max_m"), 0.31, 0.1 + 1e-9);
}

}  // namespace
}  // namespace locobench::terrains
