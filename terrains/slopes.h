// Pyramid slopes (legged_gym pyramid_sloped_terrain, Isaac Lab HfPyramidSlopedTerrain and its inverse) and the
// rough slope (legged_gym: a pyramid slope plus random uniform noise).
//
// Up and down are what a robot spawned at the centre does when it walks out of the tile, as in legged_gym's
// proportions ("stairs up" negates the step height so the centre is the bottom): pyramid_slope_up has its platform
// at the bottom, pyramid_slope_down on top. The border is at z = 0 in both.
//
// Shape: four planar faces, h = slope · (distance to the nearest border), capped at the platform. legged_gym and
// Isaac Lab use the product surface h ∝ (1 − |x|/c)(1 − |y|/c), whose gradient equals `slope` only along the centre
// lines and falls to 0 towards the corners; the planar faces make the nominal slope hold everywhere on the face.
#pragma once

#include <cstdint>

#include "terrains/heightfield.h"
#include "terrains/tile_geometry.h"

namespace locobench::terrains {

enum class Climb { kUp, kDown };

struct SlopeParams {
  double slope = 0.0;        // rise over run of each face [-]: 0.4·d (legged_gym)
  double platform_m = 3.0;   // side of the flat square platform at the centre [m]

  static SlopeParams FromDifficulty(double d) {
    SlopeParams p;
    p.slope = 0.4 * d;
    return p;
  }
  std::vector<ParamField> Fields();
};

Heightfield MakePyramidSlope(const SlopeParams& params, Climb climb, const TileGeometry& geometry);

struct RoughSlopeParams {
  double slope = 0.0;               // 0.4·d; positive: centre on top (legged_gym's rough slope), negative: centre at the bottom
  double platform_m = 3.0;          // [m]
  double noise_amplitude_m = 0.05;  // uniform noise in [-a, a] [m], legged_gym: 0.05 at every difficulty
  double noise_step_m = 0.005;      // [m]
  double downsample_m = 0.2;        // [m]

  static RoughSlopeParams FromDifficulty(double d) {
    RoughSlopeParams p;
    p.slope = 0.4 * d;
    return p;
  }
  std::vector<ParamField> Fields();
};

Heightfield MakeRoughSlope(const RoughSlopeParams& params, const TileGeometry& geometry, std::uint64_t seed);

// Distance from the border at which the platform starts: (min(L, W) − platform)/2, at least 0 [m].
double PlatformBorderDistance(const TileGridBuilder& builder, double platform_m);

}  // namespace locobench::terrains
