#include "terrains/tile_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"
#include "common/json_fields.h"
#include "common/random.h"

namespace locobench::terrains {

const TileInfo& TileGrid::tile(int level, int column) const {
  LOCO_DEMAND(level >= 0 && level < num_levels && column >= 0 && column < num_columns, "tile index out of range");
  return tiles[static_cast<std::size_t>(level) * num_columns + column];
}

double LevelDifficulty(int level, int num_levels) { return static_cast<double>(level) / num_levels; }

Eigen::Vector3d SpawnPoint(const Heightfield& hf, const Eigen::Vector2d& p_W_centre, double half_extent_m) {
  const double cell = hf.cell_size_m();
  const Eigen::Vector2d lo = (p_W_centre.array() - half_extent_m - hf.origin_m().array()) / cell;
  const Eigen::Vector2d hi = (p_W_centre.array() + half_extent_m - hf.origin_m().array()) / cell;
  const int ix0 = std::clamp(static_cast<int>(std::ceil(lo.x() - 1e-9)), 0, hf.nx() - 1);
  const int iy0 = std::clamp(static_cast<int>(std::ceil(lo.y() - 1e-9)), 0, hf.ny() - 1);
  // Half-open [c − e, c + e) like legged_gym's slice, so a riser exactly 1 m ahead is not under the spawn.
  const int ix1 = std::clamp(static_cast<int>(std::ceil(hi.x() - 1e-9)) - 1, 0, hf.nx() - 1);
  const int iy1 = std::clamp(static_cast<int>(std::ceil(hi.y() - 1e-9)) - 1, 0, hf.ny() - 1);
  double z = -std::numeric_limits<double>::infinity();
  for (int iy = iy0; iy <= iy1; ++iy)
    for (int ix = ix0; ix <= ix1; ++ix) z = std::max(z, hf.at(ix, iy));
  if (!std::isfinite(z)) z = hf.HeightAt(p_W_centre.x(), p_W_centre.y());
  return {p_W_centre.x(), p_W_centre.y(), z};
}

TileGrid MakeTileGrid(const TileGridSpec& spec, std::uint64_t seed) {
  if (spec.num_levels < 1) throw InputError("", "num_levels", "must be at least 1, got " + std::to_string(spec.num_levels));
  if (spec.columns.empty()) throw InputError("", "columns", "needs at least one terrain");
  if (!(spec.border_m >= 0.0)) throw InputError("", "border_m", "must be >= 0, got " + FormatNumber(spec.border_m));
  const int levels = spec.num_levels;
  const int columns = static_cast<int>(spec.columns.size());
  const double cell = spec.cell_size_m;
  if (!(cell > 0.0)) throw InputError("", "cell_size_m", "must be > 0, got " + FormatNumber(cell));
  const int tile_cells_x = static_cast<int>(std::lround(spec.tile_length_m / cell));
  const int tile_cells_y = static_cast<int>(std::lround(spec.tile_width_m / cell));
  if (tile_cells_x < 1 || tile_cells_y < 1) throw InputError("", "tile_length_m", "tile smaller than one cell");
  const int border_cells = static_cast<int>(std::lround(spec.border_m / cell));
  const int nx = levels * tile_cells_x + 1 + 2 * border_cells;
  const int ny = columns * tile_cells_y + 1 + 2 * border_cells;
  std::vector<double> heights(static_cast<std::size_t>(nx) * ny, 0.0);
  const Eigen::Vector2d origin(-border_cells * cell, -border_cells * cell);

  std::vector<TileInfo> tiles;
  std::vector<Heightfield> tile_fields;
  for (int level = 0; level < levels; ++level) {
    for (int column = 0; column < columns; ++column) {
      TerrainSpec tile_spec = spec.columns[column];
      tile_spec.difficulty = LevelDifficulty(level, levels);
      tile_spec.length_m = tile_cells_x * cell;
      tile_spec.width_m = tile_cells_y * cell;
      tile_spec.cell_size_m = cell;
      ResolvedTerrain resolved;
      Heightfield tile = [&] {
        try {
          resolved = ResolveTerrain(tile_spec);
          return MakeTerrain(tile_spec, MixSeed(seed, static_cast<std::uint64_t>(level) * 65536u + column));
        } catch (const InputError& error) {
          throw InputError("", "columns[" + std::to_string(column) + "]." + error.field(), error.message());
        }
      }();
      LOCO_DEMAND(tile.nx() == tile_cells_x + 1 && tile.ny() == tile_cells_y + 1, "tile sample count");
      const int ox = border_cells + level * tile_cells_x;
      const int oy = border_cells + column * tile_cells_y;
      for (int iy = 0; iy < tile.ny(); ++iy)
        for (int ix = 0; ix < tile.nx(); ++ix)
          heights[static_cast<std::size_t>(oy + iy) * nx + ox + ix] = tile.at(ix, iy);
      TileInfo info;
      info.level = level;
      info.column = column;
      info.type = tile_spec.type;
      info.difficulty = tile_spec.difficulty;
      info.p_W_centre = origin + cell * Eigen::Vector2d(ox + 0.5 * tile_cells_x, oy + 0.5 * tile_cells_y);
      info.goal_yaw_rad = resolved.goal_yaw_rad;
      tiles.push_back(info);
    }
  }
  TileGrid grid{Heightfield(nx, ny, cell, origin, std::move(heights)), std::move(tiles), levels, columns};
  // Spawn heights from the assembled field, so a shared border sample overwritten by a neighbour is accounted for.
  for (TileInfo& info : grid.tiles) info.p_W_spawn = SpawnPoint(grid.heightfield, info.p_W_centre);
  return grid;
}

}  // namespace locobench::terrains
