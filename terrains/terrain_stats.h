// Statistics measured on a generated heightfield (never copied from its parameters), so that a test can check a
// generator against the published formula and `locobench terrain` can show what a tile really contains.
//
// Which statistics a type has:
//   all:                       min_height_m, max_height_m
//   pyramid_stairs_*:          num_steps, step_height_m (median), step_height_min_m, step_height_max_m, tread_m
//                              (median), tread_min_m, tread_max_m, riser_ramp_m: measured along the centre row from
//                              the border to the centre (the outermost ring and the top platform are not treads)
//   stairs_straight:           the same for the flight up and down along the centre row, plus landing_m
//   pyramid_slope_*:           slope (least-squares rise over run on the faces, away from the platform edge)
//   rough_slope:               slope, roughness_rms_m (RMS residual about the fitted faces)
//   random_uniform:            roughness_rms_m (RMS about the mean)
//   discrete_obstacles:        obstacle_height_m (largest |h|)
//   stepping_stones:           stone_size_m, stone_gap_m (most frequent run lengths along x inside stone rows),
//                              hole_depth_m
//   gaps:                      gap_width_m (along the centre row), gap_depth_m
//   pits:                      pit_depth_m
//   waves:                     wave_amplitude_m ((max − min)/2)
// Lengths measured in samples are multiples of the cell: a 0.31 m tread on 0.02 m cells reads 0.30 or 0.32.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "terrains/heightfield.h"
#include "terrains/terrain_registry.h"

namespace locobench::terrains {

struct TerrainStatistic {
  std::string name;
  double value;
};
using TerrainStatistics = std::vector<TerrainStatistic>;

// `resolved` tells the type and where the platform is (to pick the measured region); the heightfield must be a tile
// centred as MakeTerrain makes it.
TerrainStatistics MeasureTerrain(const Heightfield& heightfield, const ResolvedTerrain& resolved);

std::optional<double> FindStatistic(const TerrainStatistics& statistics, const std::string& name);

}  // namespace locobench::terrains
