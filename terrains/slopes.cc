#include "terrains/slopes.h"

#include <algorithm>

#include "common/random.h"
#include "terrains/random_uniform.h"

namespace locobench::terrains {

std::vector<ParamField> SlopeParams::Fields() {
  return {
      {"slope", &slope, 0.0, 10.0, false, "rise over run of each face; 0.4·d"},
      {"platform_m", &platform_m, 0.0, 1000.0, false, "side of the central platform [m]"},
  };
}

std::vector<ParamField> RoughSlopeParams::Fields() {
  return {
      {"slope", &slope, -10.0, 10.0, false, "rise over run; 0.4·d; positive: centre on top"},
      {"platform_m", &platform_m, 0.0, 1000.0, false, "side of the central platform [m]"},
      {"noise_amplitude_m", &noise_amplitude_m, 0.0, 10.0, false, "noise in [-a, a] [m]"},
      {"noise_step_m", &noise_step_m, 1e-4, 1.0, false, "spacing of drawn noise values [m]"},
      {"downsample_m", &downsample_m, 0.0, 100.0, true, "spacing of the noise grid [m]", true},
  };
}

double PlatformBorderDistance(const TileGridBuilder& b, double platform_m) {
  return std::max(0.0, std::min(b.half_length_m(), b.half_width_m()) - 0.5 * platform_m);
}

namespace {

// Signed pyramid: rises by `slope` per metre from the border inward up to the platform.
void FillPyramid(TileGridBuilder& b, double slope, double platform_m) {
  const double cap_m = PlatformBorderDistance(b, platform_m);
  for (int iy = 0; iy < b.ny(); ++iy)
    for (int ix = 0; ix < b.nx(); ++ix) b.h(ix, iy) = slope * std::min(b.BorderDistance(ix, iy), cap_m);
}

}  // namespace

Heightfield MakePyramidSlope(const SlopeParams& p, Climb climb, const TileGeometry& geometry) {
  TileGridBuilder builder(geometry);
  // Walking out climbs when the centre is the bottom.
  FillPyramid(builder, climb == Climb::kUp ? -p.slope : p.slope, p.platform_m);
  return builder.Build();
}

Heightfield MakeRoughSlope(const RoughSlopeParams& p, const TileGeometry& geometry, std::uint64_t seed) {
  TileGridBuilder builder(geometry);
  FillPyramid(builder, p.slope, p.platform_m);
  Rng rng(MixSeed(seed, HashName("rough_slope")));
  AddUniformNoise(builder, p.noise_amplitude_m, p.noise_step_m, p.downsample_m, rng);
  return builder.Build();
}

}  // namespace locobench::terrains
