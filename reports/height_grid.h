// HeightGrid: a plain terrain height grid for plotting, so reports/ does not depend on terrains/ (bench/ converts a
// terrains::Heightfield into one).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace locobench::reports {

struct HeightGrid {
  int nx = 0;                                          // cells along world x
  int ny = 0;                                          // cells along world y
  double cell_m = 0.1;                                 // cell edge length [m]
  Eigen::Vector2d origin_W = Eigen::Vector2d::Zero();  // world (x, y) of the corner of cell (0, 0) [m]
  std::vector<double> heights_m;                       // (ny x nx), row-major: heights_m[iy * nx + ix] [m]

  double At(int ix, int iy) const { return heights_m[static_cast<size_t>(iy) * static_cast<size_t>(nx) + static_cast<size_t>(ix)]; }
  double size_x_m() const { return nx * cell_m; }
  double size_y_m() const { return ny * cell_m; }
};

}  // namespace locobench::reports
