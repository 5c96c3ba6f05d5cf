#include "terrains/pits.h"

#include <algorithm>
#include <cmath>

namespace locobench::terrains {

std::vector<ParamField> PitParams::Fields() {
  return {
      {"pit_depth_m", &pit_depth_m, 0.0, 1000.0, false, "depth of the central square [m]; 1.0·d"},
      {"platform_m", &platform_m, 0.0, 1000.0, false, "side of the central square [m]"},
  };
}

Heightfield MakePit(const PitParams& p, const TileGeometry& geometry) {
  TileGridBuilder b(geometry);
  b.Fill([&](double x, double y) {
    return std::max(std::abs(x), std::abs(y)) < 0.5 * p.platform_m - 1e-9 ? -p.pit_depth_m : 0.0;
  });
  return b.Build();
}

}  // namespace locobench::terrains
