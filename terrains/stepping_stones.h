// Stepping stones (legged_gym / isaacgym stepping_stones_terrain): square stones in rows along x, each row shifted by
// a random offset, separated by gaps that drop to deep holes; a flat platform at the centre.
#pragma once

#include <cstdint>

#include "terrains/heightfield.h"
#include "terrains/tile_geometry.h"

namespace locobench::terrains {

struct SteppingStonesParams {
  double stone_size_m = 1.575;  // side of a stone [m]: 1.5·(1.05 − d) (legged_gym); below two cells at d > 0.8
                                // with 0.1 m cells, so ask for a finer cell_size_m there
  double stone_gap_m = 0.05;    // gap between stones [m]: 0.05 at d = 0, else 0.1 (legged_gym)
  double hole_depth_m = 10.0;   // depth of the holes [m] (legged_gym: −10 m)
  double stone_height_m = 0.0;  // stone tops uniform in [−h, h] [m] (legged_gym max_height 0)
  double platform_m = 4.0;      // flat square at the centre [m]

  static SteppingStonesParams FromDifficulty(double d) {
    SteppingStonesParams p;
    p.stone_size_m = 1.5 * (1.05 - d);
    p.stone_gap_m = d == 0.0 ? 0.05 : 0.1;
    return p;
  }
  std::vector<ParamField> Fields();
};

Heightfield MakeSteppingStones(const SteppingStonesParams& params, const TileGeometry& geometry, std::uint64_t seed);

}  // namespace locobench::terrains
