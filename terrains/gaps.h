// Gap (legged_gym gap_terrain): a square ring of deep ground around the central platform; the robot must step across.
#pragma once

#include "terrains/heightfield.h"
#include "terrains/tile_geometry.h"

namespace locobench::terrains {

struct GapParams {
  double gap_width_m = 0.0;  // ring width [m]: 1.0·d (legged_gym); 0: no gap
  double gap_depth_m = 5.0;  // [m] (legged_gym: −1000 × 0.005 m)
  double platform_m = 3.0;   // side of the central platform [m]

  static GapParams FromDifficulty(double d) {
    GapParams p;
    p.gap_width_m = 1.0 * d;
    return p;
  }
  std::vector<ParamField> Fields();
};

Heightfield MakeGap(const GapParams& params, const TileGeometry& geometry);

}  // namespace locobench::terrains
