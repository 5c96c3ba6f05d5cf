// Heightfield: an immutable grid of terrain heights, the one thing every terrain generator produces and that sim/
// turns into Bullet ground, policies sample for height scans and the PNG export draws.
//
// Sample (ix, iy) sits at p_W = origin + (ix, iy)·cell and is stored at index iy·nx + ix (row-major in y, the layout
// btHeightfieldTerrainShape reads). Between samples the surface is the piecewise-linear one that Bullet collides
// with: each cell is split into two triangles along the diagonal from (ix + 1, iy) to (ix, iy + 1). On cells whose
// four corners are coplanar (flat ground, stair treads and risers, planar slopes) this equals bilinear interpolation;
// on twisted cells (rough ground) it is the surface the robot actually stands on, so a height scan agrees with the
// physics to rounding error instead of to a few millimetres.
//
// A stepped terrain also carries its exact geometry (StepGeometry: flat cells and vertical risers). The samples are
// then that geometry sampled at the grid points, and HeightAt reads the geometry itself: the surface sim/ builds
// for such a terrain. WithoutSteps() drops it, for users who want the sampled heightfield as the ground.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "terrains/step_geometry.h"

namespace locobench::terrains {

class Heightfield {
 public:
  // heights_m: (nx·ny), index iy·nx + ix. Needs nx, ny >= 2 and cell_size_m > 0 (checked always).
  // steps: the exact geometry the samples were taken from, or null.
  Heightfield(int nx, int ny, double cell_size_m, Eigen::Vector2d p_W_origin_m, std::vector<double> heights_m,
              std::shared_ptr<const StepGeometry> steps = nullptr);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double cell_size_m() const { return cell_size_m_; }
  // World position of sample (0, 0) [m].
  Eigen::Vector2d origin_m() const { return p_W_origin_m_; }
  const std::vector<double>& heights_m() const { return heights_m_; }

  // Height of sample (ix, iy) [m]; indices must be in range (checked).
  double at(int ix, int iy) const;
  // World xy of sample (ix, iy) [m].
  Eigen::Vector2d SamplePosition(int ix, int iy) const;
  // Extent covered by the samples: ((nx − 1)·cell, (ny − 1)·cell) [m].
  Eigen::Vector2d size_m() const;
  Eigen::Vector2d centre_m() const { return p_W_origin_m_ + 0.5 * size_m(); }

  // Surface height at world (x, y) [m]: the exact geometry where there is one (its edge rule: the top of a riser),
  // else linear on Bullet's two triangles per cell (see the file comment); points outside the grid are clamped to
  // the border.
  double HeightAt(double x_m, double y_m) const;

  // The exact geometry of a stepped terrain, or null.
  const StepGeometry* steps() const { return steps_.get(); }
  // The same samples without the exact geometry: the ground is then the sampled heightfield.
  Heightfield WithoutSteps() const;

  double min_height_m() const { return min_height_m_; }
  double max_height_m() const { return max_height_m_; }

  // Byte-level equality of the whole field (dimensions, cell, origin, every height and the exact geometry).
  bool operator==(const Heightfield& other) const;

 private:
  int nx_;
  int ny_;
  double cell_size_m_;
  Eigen::Vector2d p_W_origin_m_;
  std::vector<double> heights_m_;
  std::shared_ptr<const StepGeometry> steps_;
  double min_height_m_;
  double max_height_m_;
};

}  // namespace locobench::terrains
