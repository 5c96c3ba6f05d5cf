// Tile grids like legged_gym's curriculum terrain: levels (rows, along x) × columns (types, along y), difficulty
// level/num_levels per row, one heightfield for the whole grid, and per tile a spawn point and (for directional
// types) a goal direction.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "terrains/heightfield.h"
#include "terrains/terrain_registry.h"

namespace locobench::terrains {

struct TileGridSpec {
  int num_levels = 10;               // rows, along x (legged_gym num_rows)
  std::vector<TerrainSpec> columns;  // one per column, along y; each column's difficulty is replaced per level
  double tile_length_m = 8.0;        // every tile has the same size and cell [m]
  double tile_width_m = 8.0;
  double cell_size_m = 0.1;
  double border_m = 0.0;             // flat border around the grid [m] (legged_gym: 25)
};

struct TileInfo {
  int level = 0;
  int column = 0;
  std::string type;
  double difficulty = 0.0;
  Eigen::Vector2d p_W_centre = Eigen::Vector2d::Zero();  // [m]
  Eigen::Vector3d p_W_spawn = Eigen::Vector3d::Zero();   // centre, z = highest point of the central 2 × 2 m [m]
  std::optional<double> goal_yaw_rad;                    // directional types: walk along this heading
};

struct TileGrid {
  Heightfield heightfield;
  std::vector<TileInfo> tiles;  // level-major: index level·num_columns + column
  int num_levels = 0;
  int num_columns = 0;
  const TileInfo& tile(int level, int column) const;
};

// Difficulty of a level: level / num_levels (legged_gym), so the top row is 0.9 with 10 levels.
double LevelDifficulty(int level, int num_levels);

// Tile (level, column) has its corner at (level·L, column·W); tiles share their border samples (the later tile
// wins). Each tile draws from its own stream of `seed`. Throws InputError for bad specs (fields "num_levels",
// "columns[i]....").
TileGrid MakeTileGrid(const TileGridSpec& spec, std::uint64_t seed);

// Spawn point over a tile centre: z is the highest sample within the square [c − e, c + e) with e = half_extent_m
// [m] (legged_gym: the central 2 × 2 m, half-open as its array slice).
Eigen::Vector3d SpawnPoint(const Heightfield& heightfield, const Eigen::Vector2d& p_W_centre,
                           double half_extent_m = 1.0);

}  // namespace locobench::terrains
