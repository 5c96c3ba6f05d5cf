// Waves (Isaac Lab HfWaveTerrain): h = A·(cos(2πx/λ) + cos(2πy/λ))/2 about the tile centre, a crest under the spawn.
#pragma once

#include "terrains/heightfield.h"
#include "terrains/tile_geometry.h"

namespace locobench::terrains {

struct WavesParams {
  double amplitude_m = 0.0;   // half the crest-to-trough height [m]: 0.2·d (our mapping; Isaac Lab lerps its
                              // amplitude_range by difficulty the same way)
  double wavelength_m = 2.0;  // [m]

  static WavesParams FromDifficulty(double d) {
    WavesParams p;
    p.amplitude_m = 0.2 * d;
    return p;
  }
  std::vector<ParamField> Fields();
};

Heightfield MakeWaves(const WavesParams& params, const TileGeometry& geometry);

}  // namespace locobench::terrains
