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
  StepPainter painter = b.Painter(0.0);
  painter.Paint(-0.5 * p.platform_m, 0.5 * p.platform_m, -0.5 * p.platform_m, 0.5 * p.platform_m, -p.pit_depth_m);
  return b.Build(painter);
}

}  // namespace locobench::terrains
