#include "terrains/gaps.h"

#include <algorithm>
#include <cmath>

namespace locobench::terrains {

std::vector<ParamField> GapParams::Fields() {
  return {
      {"gap_width_m", &gap_width_m, 0.0, 1000.0, false, "width of the ring [m]; 1.0·d"},
      {"gap_depth_m", &gap_depth_m, 0.0, 1000.0, false, "depth of the ring [m]"},
      {"platform_m", &platform_m, 0.0, 1000.0, false, "side of the central platform [m]"},
  };
}

Heightfield MakeGap(const GapParams& p, const TileGeometry& geometry) {
  TileGridBuilder b(geometry);
  const double inner_m = 0.5 * p.platform_m;
  const double outer_m = inner_m + p.gap_width_m;
  // Square rings, as the tile: the gap's outer square, then the platform inside it.
  StepPainter painter = b.Painter(0.0);
  painter.Paint(-outer_m, outer_m, -outer_m, outer_m, -p.gap_depth_m);
  painter.Paint(-inner_m, inner_m, -inner_m, inner_m, 0.0);
  return b.Build(painter);
}

}  // namespace locobench::terrains
