#include "terrains/tile_grid.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace locobench::terrains {
namespace {

TileGridSpec Curriculum() {
  TileGridSpec spec;
  spec.num_levels = 4;
  spec.columns = {{"pyramid_slope_up", 0, {}, 0, 0, 0, ""},
                  {"pyramid_stairs_down", 0, {}, 0, 0, 0, ""},
                  {"stairs_straight", 0, {{"num_steps", 3}, {"landing_m", 0.5}}, 0, 0, 0, ""}};
  spec.cell_size_m = 0.05;
  spec.border_m = 1.0;
  return spec;
}

TEST(TileGrid, LayoutDifficultyAndSpawn) {
  const TileGrid grid = MakeTileGrid(Curriculum(), 3);
  EXPECT_EQ(grid.tiles.size(), 12u);
  EXPECT_NEAR(grid.heightfield.size_m().x(), 4 * 8.0 + 2.0, 1e-9);
  EXPECT_NEAR(grid.heightfield.size_m().y(), 3 * 8.0 + 2.0, 1e-9);
  const TileInfo& t = grid.tile(2, 1);
  EXPECT_EQ(t.type, "pyramid_stairs_down");
  EXPECT_DOUBLE_EQ(t.difficulty, 0.5);  // level / num_levels
  EXPECT_TRUE(t.p_W_centre.isApprox(Eigen::Vector2d(20.0, 12.0)));
  // Stairs down: the spawn is on the top platform, 8 rings of 0.14 m.
  EXPECT_NEAR(t.p_W_spawn.z(), 8 * 0.14, 1e-9);
  EXPECT_FALSE(t.goal_yaw_rad.has_value());
  // Slope up at level 3: the centre is the bottom.
  EXPECT_NEAR(grid.tile(3, 0).p_W_spawn.z(), -0.4 * 0.75 * 2.5, 1e-9);
  ASSERT_TRUE(grid.tile(1, 2).goal_yaw_rad.has_value());
  // The border is flat.
  EXPECT_EQ(grid.heightfield.HeightAt(-0.5, -0.5), 0.0);
}

TEST(TileGrid, SpawnIsHighestPointOfCentralSquare) {
  // A single spike 0.9 m from the centre is inside the 2 × 2 m square; one at 1.2 m is not.
  std::vector<double> heights(21 * 21, 0.0);
  heights[10 * 21 + 19] = 0.5;  // (ix 19, iy 10): 0.9 m from the centre (10, 10) at 0.1 m cells
  heights[10 * 21 + 16] = 0.3;  // 0.6 m
  const Heightfield hf(21, 21, 0.1, {-1.0, -1.0}, heights);
  EXPECT_NEAR(SpawnPoint(hf, {0.0, 0.0}, 0.5).z(), 0.0, 1e-12);
  EXPECT_NEAR(SpawnPoint(hf, {0.0, 0.0}, 0.7).z(), 0.3, 1e-12);
  EXPECT_NEAR(SpawnPoint(hf, {0.0, 0.0}).z(), 0.5, 1e-12);
  // Half-open: a sample exactly e ahead is outside, one exactly e behind is inside.
  EXPECT_NEAR(SpawnPoint(hf, {0.0, 0.0}, 0.9).z(), 0.3, 1e-12);
  EXPECT_NEAR(SpawnPoint(hf, {1.5, 0.0}, 0.6).z(), 0.5, 1e-12);
}

TEST(TileGrid, DeterministicAndErrorsNameTheColumn) {
  EXPECT_TRUE(MakeTileGrid(Curriculum(), 3).heightfield == MakeTileGrid(Curriculum(), 3).heightfield);
  TileGridSpec bad = Curriculum();
  bad.columns[1].type = "nope";
  try {
    MakeTileGrid(bad, 0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "columns[1].type");
  }
  bad = Curriculum();
  bad.num_levels = 0;
  EXPECT_THROW(MakeTileGrid(bad, 0), InputError);
}

}  // namespace
}  // namespace locobench::terrains
