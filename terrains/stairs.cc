#include "terrains/stairs.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.h"

namespace locobench::terrains {

std::vector<ParamField> StairsParams::Fields() {
  return {
      {"step_height_m", &step_height_m, 0.0, 10.0, false, "riser height [m]; 0.05 + 0.18·d"},
      {"tread_m", &tread_m, 0.0, 100.0, true, "tread depth [m]", true},
      {"platform_m", &platform_m, 0.0, 1000.0, false, "minimum side of the central platform [m]"},
  };
}

std::vector<ParamField> StraightStairsParams::Fields() {
  return {
      {"step_height_m", &step_height_m, 0.0, 10.0, false, "riser height [m]; 0.05 + 0.18·d"},
      {"tread_m", &tread_m, 0.0, 100.0, true, "tread depth [m]", true},
      {"num_steps", &num_steps, 1.0, 1000.0, false, "risers per flight (an integer)"},
      {"landing_m", &landing_m, 0.0, 1000.0, false, "landing between the flights [m]"},
      {"start_m", &start_m, 0.0, 1000.0, false, "tile centre to first riser, along +x [m]"},
  };
}

Heightfield MakePyramidStairs(const StairsParams& p, Climb climb, const TileGeometry& geometry) {
  TileGridBuilder b(geometry);
  const double cap_m = PlatformBorderDistance(b, p.platform_m);
  const int rings = static_cast<int>(std::floor(cap_m / p.tread_m + 1e-9));
  const double sign = climb == Climb::kUp ? -1.0 : 1.0;
  // Round the riser, not the accumulated height, so that every riser is the same (legged_gym rounds it too).
  const double step_m = Quantize(p.step_height_m, geometry.vertical_quantum_m);
  // Ring k covers border distances [k·tread, (k+1)·tread); the border ring is at z = 0. Each ring's square is
  // painted over the outer ones.
  StepPainter painter = b.Painter(0.0);
  for (int ring = 1; ring <= rings; ++ring) {
    const double inset_m = ring * p.tread_m;
    painter.Paint(-b.half_length_m() + inset_m, b.half_length_m() - inset_m, -b.half_width_m() + inset_m,
                  b.half_width_m() - inset_m, sign * step_m * ring);
  }
  return b.Build(painter);
}

Heightfield MakeStraightStairs(const StraightStairsParams& p, const TileGeometry& geometry) {
  TileGridBuilder b(geometry);
  const int n = static_cast<int>(std::lround(p.num_steps));
  if (std::abs(p.num_steps - n) > 1e-9)
    throw InputError("", "params.num_steps", "must be an integer, got " + std::to_string(p.num_steps));
  // First up riser at start, the last one (n−1) treads later; the landing; then n risers down.
  const double up_begin_m = p.start_m;
  const double down_begin_m = up_begin_m + (n - 1) * p.tread_m + p.landing_m;
  const double end_m = down_begin_m + (n - 1) * p.tread_m;
  // Keep at least one tread of flat ground after the last riser so the flight ends on a full step.
  if (end_m + p.tread_m > b.half_length_m() + 1e-9) {
    throw InputError("", "length_m",
                     "stairs_straight needs a tile of at least " + std::to_string(2.0 * (end_m + p.tread_m)) +
                         " m for these params, got " + std::to_string(2.0 * b.half_length_m()));
  }
  const double step_m = Quantize(p.step_height_m, geometry.vertical_quantum_m);  // equal risers, as above
  // Nested slabs: slab k spans from up riser k to down riser n−1−k at height (k + 1)·step.
  StepPainter painter = b.Painter(0.0);
  for (int k = 0; k < n; ++k) {
    painter.Paint(up_begin_m + k * p.tread_m, down_begin_m + (n - 1 - k) * p.tread_m, -b.half_width_m(),
                  b.half_width_m(), step_m * (k + 1));
  }
  return b.Build(painter);
}

}  // namespace locobench::terrains
