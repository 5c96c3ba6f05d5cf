// legged_gym's terrain curriculum rule on constructed episodes: promotion past half a tile, demotion below half the
// commanded distance, the bounds, the random level after the last one, and the environments' columns.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "train/terrain_curriculum.h"

namespace locobench::train {
namespace {

CurriculumConfig TenLevels() {
  CurriculumConfig c;
  c.enabled = true;
  return c;
}

TEST(TerrainCurriculumTest, LevelDifficultyIsRowOverRowsAsLeggedGym) {
  const CurriculumConfig c = TenLevels();
  EXPECT_DOUBLE_EQ(LevelDifficulty(0, c), 0.0);
  EXPECT_DOUBLE_EQ(LevelDifficulty(5, c), 0.5);
  EXPECT_DOUBLE_EQ(LevelDifficulty(9, c), 0.9);
}

TEST(TerrainCurriculumTest, UpPastHalfATileDownBelowHalfTheCommandedDistance) {
  const CurriculumConfig c = TenLevels();
  Rng rng(1);
  // 8 m tile: up beyond 4 m.
  EXPECT_EQ(NextLevel(3, {4.1, 10.0, 8.0}, c, &rng), 4);
  EXPECT_EQ(NextLevel(3, {3.9, 7.0, 8.0}, c, &rng), 3);   // 3.9 ≥ 0.5 · 7: stays
  EXPECT_EQ(NextLevel(3, {3.4, 7.0, 8.0}, c, &rng), 2);   // 3.4 < 3.5: down
  EXPECT_EQ(NextLevel(3, {5.0, 20.0, 8.0}, c, &rng), 4);  // past half a tile wins over the commanded distance
  EXPECT_EQ(NextLevel(0, {0.0, 4.0, 8.0}, c, &rng), 0);   // no level below 0
  EXPECT_EQ(NextLevel(3, {0.0, 0.0, 8.0}, c, &rng), 3);   // asked to stand and stood: stays
  // Off the tile with the base 3.8 m out (a front foot crossed the edge first), asked for 12 m: up, not down.
  EXPECT_EQ(NextLevel(3, {3.8, 12.0, 8.0, /*left_tile=*/true}, c, &rng), 4);
  EXPECT_EQ(NextLevel(3, {3.8, 12.0, 8.0, /*left_tile=*/false}, c, &rng), 2);
}

TEST(TerrainCurriculumTest, WalkingOffTheLastLevelGoesToARandomLevel) {
  const CurriculumConfig c = TenLevels();
  Rng rng(7);
  std::set<int> seen;
  for (int k = 0; k < 200; ++k) {
    const int next = NextLevel(9, {4.5, 1.0, 8.0}, c, &rng);
    EXPECT_GE(next, 0);
    EXPECT_LT(next, 10);
    seen.insert(next);
  }
  EXPECT_EQ(seen.size(), 10u);                           // every level reached
  EXPECT_EQ(NextLevel(9, {1.0, 1.0, 8.0}, c, &rng), 9);  // not promoted: stays on the last level
}

TEST(TerrainCurriculumTest, FirstLevelsStayUpToTheInitialMaximumAndRepeatWithTheSeed) {
  CurriculumConfig c = TenLevels();
  Rng a(3), b(3);
  const std::vector<int> levels = InitialLevels(400, c, &a);
  EXPECT_EQ(levels, InitialLevels(400, c, &b));
  std::set<int> seen(levels.begin(), levels.end());
  EXPECT_EQ(seen, (std::set<int>{0, 1, 2, 3, 4, 5}));
}

TEST(TerrainCurriculumTest, ColumnsAreBlocksInProportionToTheWeights) {
  EXPECT_EQ(AssignColumns({2.0, 1.0, 1.0}, 8), (std::vector<int>{0, 0, 0, 0, 1, 1, 2, 2}));
  EXPECT_EQ(AssignColumns({1.0}, 3), (std::vector<int>{0, 0, 0}));
  const std::vector<int> columns = AssignColumns({1.0, 1.0, 1.0}, 16);
  EXPECT_EQ(std::count(columns.begin(), columns.end(), 0), 5);
  EXPECT_EQ(std::count(columns.begin(), columns.end(), 1), 6);  // round(16 · 2/3) = 11
  EXPECT_EQ(std::count(columns.begin(), columns.end(), 2), 5);
}

TEST(TerrainCurriculumTest, MeanLevelPerColumnAveragesEachColumnsEnvironments) {
  const std::vector<double> means = MeanLevelPerColumn({0, 0, 1, 1, 1}, {2, 4, 0, 3, 3}, 3);
  ASSERT_EQ(means.size(), 3u);
  EXPECT_DOUBLE_EQ(means[0], 3.0);
  EXPECT_DOUBLE_EQ(means[1], 2.0);
  EXPECT_TRUE(std::isnan(means[2]));  // no environment there
}

}  // namespace
}  // namespace locobench::train
