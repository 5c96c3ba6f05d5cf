#include "terrains/waves.h"

#include <cmath>
#include <numbers>

namespace locobench::terrains {

std::vector<ParamField> WavesParams::Fields() {
  return {
      {"amplitude_m", &amplitude_m, 0.0, 10.0, false, "half the crest-to-trough height [m]; 0.2·d"},
      {"wavelength_m", &wavelength_m, 0.0, 1000.0, true, "wavelength [m]", true},
  };
}

Heightfield MakeWaves(const WavesParams& p, const TileGeometry& geometry) {
  TileGridBuilder b(geometry);
  const double k = 2.0 * std::numbers::pi / p.wavelength_m;
  // std::cos may differ in the last bit between C libraries; rounding to the vertical quantum hides that.
  b.Fill([&](double x, double y) { return 0.5 * p.amplitude_m * (std::cos(k * x) + std::cos(k * y)); });
  return b.Build();
}

}  // namespace locobench::terrains
