// Constructed terrains for the built-in controller tests: a heightfield sampled from a function, without a generator.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <utility>
#include <vector>

#include "terrains/heightfield.h"

namespace locobench::policies::builtin::testing {

// nx × ny samples cell_m apart from origin (the first sample's world xy), with heights h(x, y).
inline terrains::Heightfield MakeField(int nx, int ny, double cell_m, const Eigen::Vector2d& origin,
                                       const std::function<double(double, double)>& h) {
  std::vector<double> heights(static_cast<size_t>(nx * ny));
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      heights[static_cast<size_t>(iy * nx + ix)] = h(origin.x() + ix * cell_m, origin.y() + iy * cell_m);
    }
  }
  return terrains::Heightfield(nx, ny, cell_m, origin, std::move(heights));
}

}  // namespace locobench::policies::builtin::testing
