// Flat ground at z = 0: the reference terrain, and the long runway a speed test needs (ask for length_m = 24).
#pragma once

#include "terrains/heightfield.h"
#include "terrains/tile_geometry.h"

namespace locobench::terrains {

// No physical parameters: difficulty has no effect.
struct FlatParams {
  static FlatParams FromDifficulty(double /*difficulty*/) { return {}; }
  std::vector<ParamField> Fields() { return {}; }
};

Heightfield MakeFlat(const FlatParams& params, const TileGeometry& geometry);

}  // namespace locobench::terrains
