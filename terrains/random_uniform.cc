#include "terrains/random_uniform.h"

#include <cmath>

namespace locobench::terrains {

std::vector<ParamField> RandomUniformParams::Fields() {
  return {
      {"noise_amplitude_m", &noise_amplitude_m, 0.0, 10.0, false, "heights in [-a, a] [m]; 0.02 + 0.08·d"},
      {"noise_step_m", &noise_step_m, 1e-4, 1.0, false, "spacing of drawn height values [m]"},
      {"downsample_m", &downsample_m, 0.0, 100.0, true, "spacing of the random grid [m]", true},
  };
}

namespace {

// Number of drawn levels: −a + k·step for k = 0..n−1, the last one ≤ a (numpy arange(−a, a + step, step)).
int NoiseLevels(double amplitude_m, double step_m) {
  return static_cast<int>(std::floor(2.0 * amplitude_m / step_m + 1e-9)) + 1;
}

}  // namespace

void AddUniformNoise(TileGridBuilder& b, double amplitude_m, double step_m, double downsample_m, Rng& rng) {
  const double length_m = 2.0 * b.half_length_m();
  const double width_m = 2.0 * b.half_width_m();
  const int mx = static_cast<int>(std::ceil(length_m / downsample_m - 1e-9)) + 1;
  const int my = static_cast<int>(std::ceil(width_m / downsample_m - 1e-9)) + 1;
  const int levels = NoiseLevels(amplitude_m, step_m);
  std::vector<double> coarse(static_cast<std::size_t>(mx) * my);
  for (double& value : coarse) value = -amplitude_m + step_m * static_cast<double>(rng.UniformInt(0, levels - 1));
  auto at = [&](int jx, int jy) { return coarse[static_cast<std::size_t>(jy) * mx + jx]; };
  for (int iy = 0; iy < b.ny(); ++iy) {
    const double gy = iy * b.cell_m() / downsample_m;
    const int jy = std::min(static_cast<int>(std::floor(gy + 1e-9)), my - 2);
    const double v = std::clamp(gy - jy, 0.0, 1.0);
    for (int ix = 0; ix < b.nx(); ++ix) {
      const double gx = ix * b.cell_m() / downsample_m;
      const int jx = std::min(static_cast<int>(std::floor(gx + 1e-9)), mx - 2);
      const double u = std::clamp(gx - jx, 0.0, 1.0);
      b.h(ix, iy) += (1 - u) * (1 - v) * at(jx, jy) + u * (1 - v) * at(jx + 1, jy) + (1 - u) * v * at(jx, jy + 1) +
                     u * v * at(jx + 1, jy + 1);
    }
  }
}

Heightfield MakeRandomUniform(const RandomUniformParams& p, const TileGeometry& geometry, std::uint64_t seed) {
  TileGridBuilder builder(geometry);
  Rng rng(MixSeed(seed, HashName("random_uniform")));
  AddUniformNoise(builder, p.noise_amplitude_m, p.noise_step_m, p.downsample_m, rng);
  return builder.Build();
}

double ExpectedUniformNoiseRms(double amplitude_m, double step_m, double downsample_m, double cell_size_m) {
  const int n = NoiseLevels(amplitude_m, step_m);
  // Variance of the drawn values: the discrete uniform on n levels step apart (its mean is removed by the measure).
  const double variance = step_m * step_m * (static_cast<double>(n) * n - 1.0) / 12.0;
  // A sample at fractional position (u, v) in a random-grid cell is a weighted sum of 4 independent values; its
  // variance is variance · (u² + (1−u)²)(v² + (1−v)²). Average over the sample positions within one random cell.
  const int per_cell = std::max(1, static_cast<int>(std::lround(downsample_m / cell_size_m)));
  double mean_factor_1d = 0.0;
  for (int k = 0; k < per_cell; ++k) {
    const double u = static_cast<double>(k) / per_cell;
    mean_factor_1d += u * u + (1 - u) * (1 - u);
  }
  mean_factor_1d /= per_cell;
  return std::sqrt(variance) * mean_factor_1d;
}

}  // namespace locobench::terrains
