// Stairs: legged_gym's pyramid stairs (concentric rings to a central platform; Isaac Lab MeshPyramidStairs and its
// inverse) and a straight staircase along +x (a flight up, a landing, a flight down) for directional tests such as
// the seed paper's 18 cm stairs.
//
// Both are drawn as rectangles (StepPainter): the terrain carries its exact geometry, risers vertical at k·tread
// exactly, and that is the ground by default. Its samples (the statistics, the PNG, the sampled heightfield ground on
// request) cannot hold a vertical face: there each riser is a ramp one cell wide, which is why stairs default to
// 0.02 m cells (a 0.23 m riser is then a ramp 0.02 m wide, and a tread keeps 0.29 m of its 0.31 m flat). Every
// sampled tread is within one cell of the nominal one, and errors never accumulate along a flight.
#pragma once

#include "terrains/heightfield.h"
#include "terrains/slopes.h"
#include "terrains/tile_geometry.h"

namespace locobench::terrains {

struct StairsParams {
  double step_height_m = 0.05;  // riser height [m]: 0.05 + 0.18·d (legged_gym; Isaac Lab 0.05–0.23), rounded to
                                // the vertical quantum so that all risers are equal
  double tread_m = 0.31;        // tread depth [m] (legged_gym step_width 0.31; Isaac Lab 0.3)
  double platform_m = 3.0;      // minimum side of the central platform [m]

  static StairsParams FromDifficulty(double d) {
    StairsParams p;
    p.step_height_m = 0.05 + 0.18 * d;
    return p;
  }
  std::vector<ParamField> Fields();
};

// Rings of one tread each from the border inward, as many as leave a central platform of at least platform_m
// (legged_gym adds rings while the remaining square is larger than the platform, so it can end one ring further
// with a smaller platform). kUp: the centre is the bottom (walking out climbs), kDown: the centre is the top.
Heightfield MakePyramidStairs(const StairsParams& params, Climb climb, const TileGeometry& geometry);

struct StraightStairsParams {
  double step_height_m = 0.05;  // [m]: 0.05 + 0.18·d
  double tread_m = 0.31;        // [m]
  double num_steps = 8;         // risers in each flight [-]
  double landing_m = 2.0;       // flat top between the flights [m]
  double start_m = 1.0;         // from the tile centre (the spawn point) to the first riser, along +x [m]

  static StraightStairsParams FromDifficulty(double d) {
    StraightStairsParams p;
    p.step_height_m = 0.05 + 0.18 * d;
    return p;
  }
  std::vector<ParamField> Fields();
};

// Uniform along y; throws InputError naming length_m when the flights do not fit in the tile.
Heightfield MakeStraightStairs(const StraightStairsParams& params, const TileGeometry& geometry);

// Default cell of the stairs types' samples: 0.02 m (see above).
constexpr double kStairsCellSize_m = 0.02;

}  // namespace locobench::terrains
