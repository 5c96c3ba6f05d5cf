#include "terrains/stepping_stones.h"

#include <algorithm>
#include <cmath>

#include "common/random.h"

namespace locobench::terrains {

std::vector<ParamField> SteppingStonesParams::Fields() {
  return {
      {"stone_size_m", &stone_size_m, 0.0, 1000.0, true, "side of a stone [m]; 1.5·(1.05 − d)", true},
      {"stone_gap_m", &stone_gap_m, 0.0, 1000.0, false, "gap between stones [m]; 0.05 at d = 0, else 0.1"},
      {"hole_depth_m", &hole_depth_m, 0.0, 1000.0, false, "depth of the holes [m]"},
      {"stone_height_m", &stone_height_m, 0.0, 10.0, false, "stone tops in [-h, h] [m]"},
      {"platform_m", &platform_m, 0.0, 1000.0, false, "side of the central platform [m]"},
  };
}

Heightfield MakeSteppingStones(const SteppingStonesParams& p, const TileGeometry& geometry, std::uint64_t seed) {
  TileGridBuilder b(geometry);
  Rng rng(MixSeed(seed, HashName("stepping_stones")));
  const double length_m = 2.0 * b.half_length_m();
  const double width_m = 2.0 * b.half_width_m();
  StepPainter painter = b.Painter(-p.hole_depth_m);
  const double pitch_m = p.stone_size_m + p.stone_gap_m;
  // Stone coordinates are from the tile corner.
  auto fill_rect = [&](double x0, double x1, double y0, double y1, double height_m) {
    painter.Paint(x0 - 0.5 * length_m, x1 - 0.5 * length_m, y0 - 0.5 * width_m, y1 - 0.5 * width_m, height_m);
  };
  auto draw_height = [&] { return p.stone_height_m > 0.0 ? rng.Uniform(-p.stone_height_m, p.stone_height_m) : 0.0; };
  // The last row and stone may be cut by the border.
  for (double y0 = 0.0; y0 < width_m + 1e-9; y0 += pitch_m) {
    const double y1 = y0 + p.stone_size_m;
    const double offset_m = rng.Uniform(0.0, p.stone_size_m);
    // The stone cut by the row's start, as legged_gym fills the first hole.
    if (offset_m - p.stone_gap_m > 0.0) fill_rect(0.0, offset_m - p.stone_gap_m, y0, y1, draw_height());
    for (double x0 = offset_m; x0 < length_m + 1e-9; x0 += pitch_m) fill_rect(x0, x0 + p.stone_size_m, y0, y1, draw_height());
  }
  painter.Paint(-0.5 * p.platform_m, 0.5 * p.platform_m, -0.5 * p.platform_m, 0.5 * p.platform_m, 0.0);
  return b.Build(painter);
}

}  // namespace locobench::terrains
