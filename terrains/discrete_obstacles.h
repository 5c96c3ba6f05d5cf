// Discrete obstacles (legged_gym discrete_obstacles_terrain, Isaac Lab's boxes): rectangles raised or lowered by
// one of {−H, −H/2, H/2, H}, with a flat platform at the centre.
#pragma once

#include <cstdint>

#include "terrains/heightfield.h"
#include "terrains/tile_geometry.h"

namespace locobench::terrains {

struct DiscreteObstaclesParams {
  double obstacle_height_m = 0.05;  // H [m]: 0.05 + 0.2·d (legged_gym; Isaac Lab boxes 0.05–0.2)
  double min_size_m = 1.0;          // rectangle sides are min_size + k·size_step < max_size [m] (legged_gym: 1, 1.4, 1.8)
  double max_size_m = 2.0;          // [m]
  double size_step_m = 0.4;         // grid of sizes and corner positions [m] (legged_gym: 4 cells of 0.1 m)
  double num_obstacles = 20;        // rectangles drawn [-]; later ones overwrite earlier ones
  double platform_m = 3.0;          // flat square at the centre [m]

  static DiscreteObstaclesParams FromDifficulty(double d) {
    DiscreteObstaclesParams p;
    p.obstacle_height_m = 0.05 + 0.2 * d;
    return p;
  }
  std::vector<ParamField> Fields();
};

Heightfield MakeDiscreteObstacles(const DiscreteObstaclesParams& params, const TileGeometry& geometry,
                                  std::uint64_t seed);

}  // namespace locobench::terrains
