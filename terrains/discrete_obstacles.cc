#include "terrains/discrete_obstacles.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.h"
#include "common/random.h"

namespace locobench::terrains {

std::vector<ParamField> DiscreteObstaclesParams::Fields() {
  return {
      {"obstacle_height_m", &obstacle_height_m, 0.0, 10.0, false,
       "H, heights from {-H, -H/2, H/2, H} [m]; 0.05 + 0.2·d"},
      {"min_size_m", &min_size_m, 0.0, 1000.0, true, "smallest rectangle side [m]", true},
      {"max_size_m", &max_size_m, 0.0, 1000.0, true, "rectangle sides stay below this [m]", true},
      {"size_step_m", &size_step_m, 0.0, 1000.0, true, "grid of sizes and positions [m]", true},
      {"num_obstacles", &num_obstacles, 0.0, 10000.0, false, "number of rectangles (an integer)"},
      {"platform_m", &platform_m, 0.0, 1000.0, false, "side of the central platform [m]"},
  };
}

Heightfield MakeDiscreteObstacles(const DiscreteObstaclesParams& p, const TileGeometry& geometry, std::uint64_t seed) {
  if (p.max_size_m <= p.min_size_m)
    throw InputError("", "params.max_size_m", "must be greater than min_size_m");
  const int count = static_cast<int>(std::lround(p.num_obstacles));
  if (std::abs(p.num_obstacles - count) > 1e-9)
    throw InputError("", "params.num_obstacles", "must be an integer, got " + std::to_string(p.num_obstacles));
  TileGridBuilder b(geometry);
  Rng rng(MixSeed(seed, HashName("discrete_obstacles")));
  const double length_m = 2.0 * b.half_length_m();
  const double width_m = 2.0 * b.half_width_m();
  const int size_choices = static_cast<int>(std::ceil((p.max_size_m - p.min_size_m) / p.size_step_m - 1e-9));
  // H/2 is rounded down to the vertical quantum as legged_gym's integer heights do (max_height // 2).
  const double quantum_m = geometry.vertical_quantum_m;
  const double half_m = quantum_m > 0 ? std::floor(0.5 * p.obstacle_height_m / quantum_m + 1e-9) * quantum_m
                                      : 0.5 * p.obstacle_height_m;
  const double heights_m[4] = {-p.obstacle_height_m, -half_m, half_m, p.obstacle_height_m};
  StepPainter painter = b.Painter(0.0);
  for (int k = 0; k < count; ++k) {
    const double size_x_m = p.min_size_m + p.size_step_m * static_cast<double>(rng.UniformInt(0, size_choices - 1));
    const double size_y_m = p.min_size_m + p.size_step_m * static_cast<double>(rng.UniformInt(0, size_choices - 1));
    // Corners on the size_step grid with the rectangle inside the tile (an oversize rectangle starts at the corner).
    const int slots_x = std::max(1, static_cast<int>(std::ceil((length_m - size_x_m) / p.size_step_m - 1e-9)));
    const int slots_y = std::max(1, static_cast<int>(std::ceil((width_m - size_y_m) / p.size_step_m - 1e-9)));
    const double x0_m = -0.5 * length_m + p.size_step_m * static_cast<double>(rng.UniformInt(0, slots_x - 1));
    const double y0_m = -0.5 * width_m + p.size_step_m * static_cast<double>(rng.UniformInt(0, slots_y - 1));
    const double height_m = heights_m[rng.UniformInt(0, 3)];
    painter.Paint(x0_m, x0_m + size_x_m, y0_m, y0_m + size_y_m, height_m);
  }
  // The platform where robots spawn.
  painter.Paint(-0.5 * p.platform_m, 0.5 * p.platform_m, -0.5 * p.platform_m, 0.5 * p.platform_m, 0.0);
  return b.Build(painter);
}

}  // namespace locobench::terrains
