// Pit (legged_gym pit_terrain): the central platform lowered; the robot spawns in it and climbs out.
#pragma once

#include "terrains/heightfield.h"
#include "terrains/tile_geometry.h"

namespace locobench::terrains {

struct PitParams {
  double pit_depth_m = 0.0;  // [m]: 1.0·d (legged_gym)
  double platform_m = 4.0;   // side of the lowered square [m]

  static PitParams FromDifficulty(double d) {
    PitParams p;
    p.pit_depth_m = 1.0 * d;
    return p;
  }
  std::vector<ParamField> Fields();
};

Heightfield MakePit(const PitParams& params, const TileGeometry& geometry);

}  // namespace locobench::terrains
