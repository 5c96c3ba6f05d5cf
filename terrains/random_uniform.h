// Rough ground: uniform random heights on a coarse grid, interpolated in between (Isaac Lab HfRandomUniformTerrain,
// isaacgym random_uniform_terrain). Also the noise of legged_gym's rough slope.
#pragma once

#include <cstdint>

#include "terrains/heightfield.h"
#include "common/random.h"
#include "terrains/tile_geometry.h"

namespace locobench::terrains {

struct RandomUniformParams {
  // Heights are drawn from {−a, −a + step, ..., ≤ a} [m]. Difficulty: a = 0.02 + 0.08·d, Isaac Lab's noise range
  // 0.02–0.10 m spread over difficulty (Isaac Lab itself draws from [0.02, 0.10] at every difficulty).
  double noise_amplitude_m = 0.02;
  double noise_step_m = 0.005;  // spacing of the drawn values [m] (Isaac Lab noise_step, legged_gym step)
  double downsample_m = 0.2;    // spacing of the random grid [m]; samples in between are interpolated linearly

  static RandomUniformParams FromDifficulty(double d) {
    RandomUniformParams p;
    p.noise_amplitude_m = 0.02 + 0.08 * d;
    return p;
  }
  std::vector<ParamField> Fields();
};

// Adds the interpolated noise to every sample of the builder. The random grid is anchored at the tile corner and its
// values are drawn row by row, so the result does not depend on the cell size.
void AddUniformNoise(TileGridBuilder& builder, double amplitude_m, double step_m, double downsample_m, Rng& rng);

Heightfield MakeRandomUniform(const RandomUniformParams& params, const TileGeometry& geometry, std::uint64_t seed);

// Expected RMS of the noise field over the samples of a tile, for the test and the docs: the discrete uniform's
// standard deviation times the RMS bilinear weight factor of the sample positions within the random grid.
double ExpectedUniformNoiseRms(double amplitude_m, double step_m, double downsample_m, double cell_size_m);

}  // namespace locobench::terrains
