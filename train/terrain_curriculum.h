// legged_gym's terrain curriculum (legged_robot.py `_update_terrain_curriculum`, terrain.py `curiculum`): the config's
// terrains are the columns of a grid whose rows are difficulty levels, level l at difficulty l / levels (0 … 0.9 for
// 10 levels, as legged_gym's row / num_rows). Each environment keeps one column (blocks of environments in
// proportion to the terrains' weights, as legged_gym's terrain_proportions) and moves between levels after each
// episode: up when it walked farther than half a tile from its spawn, down when it walked less than half the distance
// its commands asked for over a whole episode; one that walks off the last level goes to a random level.
//
// Unlike legged_gym's one big grid, every episode here has its own tile, and walking off it ends the episode as a
// time-out (episodes::Termination::kLeftTerrain). That is a promotion: on legged_gym's grid the robot would have walked
// on past half a tile. (Its base is then short of half a tile from a central spawn: a front foot leaves first.)
#pragma once

#include <cstdint>
#include <vector>

#include "common/random.h"

namespace locobench::train {

struct CurriculumConfig {
  bool enabled = false;
  int levels = 10;            // legged_gym's num_rows
  int initial_max_level = 5;  // first levels uniform in [0, initial_max_level] (legged_gym's max_init_terrain_level)
};

// The difficulty of a level: level / levels.
double LevelDifficulty(int level, const CurriculumConfig& config);

// The column of each of `environments` environments: contiguous blocks, block k ending at environment
// round(environments · (w_0 + … + w_k) / Σw) (a column of small weight may get none).
std::vector<int> AssignColumns(const std::vector<double>& weights, int environments);

// Every environment's first level, drawn from rng.
std::vector<int> InitialLevels(int environments, const CurriculumConfig& config, Rng* rng);

// What one finished episode walked.
struct EpisodeDistance {
  double walked_m = 0.0;     // horizontal distance of the base from its spawn point when the episode ended
  double commanded_m = 0.0;  // the commands' horizontal speed integrated over a whole episode length
  double tile_m = 0.0;       // the tile's shorter side
  bool left_tile = false;    // the episode ended because a foot or the base left the tile
};

// The level after an episode at `level` (legged_gym's rule); rng draws the random level after the last one.
int NextLevel(int level, const EpisodeDistance& episode, const CurriculumConfig& config, Rng* rng);

// The mean level of the environments of each of `columns` columns (NaN for a column without one).
std::vector<double> MeanLevelPerColumn(const std::vector<int>& column, const std::vector<int>& level, int columns);

}  // namespace locobench::train
