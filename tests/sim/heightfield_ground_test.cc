// Bullet agrees with the heightfield: spheres dropped on every terrain type, as its sampled heightfield
// (Heightfield::WithoutSteps for stepped types), rest at the geometric rest height of the sampled surface, and
// downward ray casts hit HeightAt. Exact stepped ground is checked in step_ground_test.cc. Also measures heightfield shape vs triangle mesh (the figures
// in docs/terrains.md come from this test's output; no timing is asserted).
#include "sim/heightfield_ground.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/error.h"
#include "common/random.h"
#include "terrains/terrain_registry.h"
#include "touchdown_options.h"

namespace locobench::sim {
namespace {

using terrains::Heightfield;

constexpr double kRadius_m = 0.02;

// Largest rise over run between neighbouring samples of the cells within `reach` of p.
double LocalMaxSlope(const Heightfield& hf, const Eigen::Vector2d& p, double reach_m) {
  const double cell = hf.cell_size_m();
  const int ix0 = std::max(0, static_cast<int>(std::floor((p.x() - reach_m - hf.origin_m().x()) / cell)));
  const int iy0 = std::max(0, static_cast<int>(std::floor((p.y() - reach_m - hf.origin_m().y()) / cell)));
  const int ix1 = std::min(hf.nx() - 1, static_cast<int>(std::ceil((p.x() + reach_m - hf.origin_m().x()) / cell)));
  const int iy1 = std::min(hf.ny() - 1, static_cast<int>(std::ceil((p.y() + reach_m - hf.origin_m().y()) / cell)));
  double slope = 0.0;
  for (int iy = iy0; iy <= iy1; ++iy)
    for (int ix = ix0; ix <= ix1; ++ix) {
      if (ix < ix1) slope = std::max(slope, std::abs(hf.at(ix + 1, iy) - hf.at(ix, iy)) / cell);
      if (iy < iy1) slope = std::max(slope, std::abs(hf.at(ix, iy + 1) - hf.at(ix, iy)) / cell);
    }
  return slope;
}

// Random points inside the tile (0.2 m from its border). With `rest_only`, points whose sphere would touch a cell
// steeper than 45° are skipped: next to a riser, an obstacle edge or a hole the surface is a one-cell ramp of
// slope 2–100, where a vertically moving sphere is held mostly sideways and its rest height says little about the
// surface (ray casts are checked there too).
std::vector<Eigen::Vector2d> SamplePoints(const Heightfield& hf, int count, std::uint64_t seed, bool rest_only,
                                          int* rejected = nullptr) {
  Rng rng(seed);
  std::vector<Eigen::Vector2d> points;
  int skipped = 0;
  const Eigen::Vector2d lo = hf.origin_m().array() + 0.2, hi = (hf.origin_m() + hf.size_m()).array() - 0.2;
  while (static_cast<int>(points.size()) < count) {
    const double y = rng.Uniform(lo.y(), hi.y());  // one draw per statement (argument order is unspecified)
    const Eigen::Vector2d p(rng.Uniform(lo.x(), hi.x()), y);
    if (rest_only && LocalMaxSlope(hf, p, kRadius_m + hf.cell_size_m()) > 1.0) {
      ++skipped;
      LOCO_DEMAND(skipped < 100000, "no restable points");
      continue;
    }
    points.push_back(p);
  }
  if (rejected != nullptr) *rejected = skipped;
  return points;
}

struct Agreement {
  double max_drop_error_m = 0.0;
  double max_ray_error_m = 0.0;
  double step_cpu_us = 0.0;
  double build_cpu_s = 0.0;
  int rejected = 0;
};

Agreement Check(const Heightfield& hf, GroundShape shape, int count = 200) {
  Agreement a;
  const auto rest_points = SamplePoints(hf, count, 17, true, &a.rejected);
  std::vector<double> expected, start;
  for (const auto& p : rest_points) {
    expected.push_back(SphereRestHeight(hf, p, kRadius_m));
    start.push_back(expected.back() + 0.005);
  }
  SphereDropOptions options;
  options.radius_m = kRadius_m;
  options.shape = shape;
  const SphereDropResult drop = DropSpheres(hf, rest_points, start, options);
  for (std::size_t i = 0; i < rest_points.size(); ++i)
    a.max_drop_error_m = std::max(a.max_drop_error_m, std::abs(drop.z_rest_m[i] - expected[i]));
  EXPECT_LT(drop.max_speed_mps, 1e-3);
  a.step_cpu_us = drop.step_cpu_us;
  a.build_cpu_s = drop.build_cpu_s;

  const auto ray_points = SamplePoints(hf, count, 23, false);
  const auto hits = RayCastDown(hf, ray_points, shape);
  for (std::size_t i = 0; i < ray_points.size(); ++i) {
    EXPECT_TRUE(hits[i].has_value()) << ray_points[i].transpose();
    if (hits[i]) a.max_ray_error_m = std::max(a.max_ray_error_m, std::abs(*hits[i] - hf.HeightAt(ray_points[i].x(), ray_points[i].y())));
  }
  return a;
}

TEST(HeightfieldGround, SphereRestHeightReference) {
  // Flat: h + r. A plane of slope s: h + r·√(1 + s²).
  const Heightfield flat(11, 11, 0.1, {-0.5, -0.5}, std::vector<double>(121, 0.25));
  EXPECT_NEAR(SphereRestHeight(flat, {0.03, -0.01}, 0.02), 0.27, 1e-9);
  std::vector<double> ramp(121);
  for (int iy = 0; iy < 11; ++iy)
    for (int ix = 0; ix < 11; ++ix) ramp[iy * 11 + ix] = 0.4 * 0.1 * ix;
  const Heightfield slope(11, 11, 0.1, {-0.5, -0.5}, ramp);
  EXPECT_NEAR(SphereRestHeight(slope, {0.0, 0.0}, 0.02), 0.2 + 0.02 * std::sqrt(1.16), 1e-7);
}

TEST(HeightfieldGround, BulletAgreesWithTheHeightfieldOnEveryType) {
  std::printf("%-20s %5s %9s %13s %12s %10s\n", "type", "d", "skipped", "drop_max_mm", "ray_max_mm", "step_cpu_us");
  for (const std::string& type : terrains::TerrainTypeNames()) {
    SCOPED_TRACE(type);
    const double d = 0.6;
    const Heightfield hf = terrains::MakeTerrain({type, d, {}, 0, 0, 0, ""}, 5).WithoutSteps();
    const Agreement a = Check(hf, GroundShape::kHeightfield);
    std::printf("%-20s %5.2f %9d %13.4f %12.6f %10.1f\n", type.c_str(), d, a.rejected, 1e3 * a.max_drop_error_m,
                1e3 * a.max_ray_error_m, a.step_cpu_us);
    EXPECT_LT(a.max_drop_error_m, 0.002);
    EXPECT_LT(a.max_ray_error_m, 0.001);
  }
}

// A fast touchdown: a 2 cm sphere at 6 m/s moves 3 cm in one 5 ms step, so its centre lands under the surface.
// Bullet's two-sided triangles then push it further down and it ends up under the ground (shown with the fix off);
// with one-sided contacts it is pushed back out and rests on the surface. On rough ground, on both ground shapes.
TEST(HeightfieldGround, FastTouchdownIsPushedOutNotThrough) {
  const Heightfield hf = terrains::MakeTerrain({"random_uniform", 0.3, {}, 0, 0, 0, ""}, 3);
  const auto points = SamplePoints(hf, 100, 31, true);
  std::vector<double> expected, start;
  for (const auto& p : points) {
    expected.push_back(SphereRestHeight(hf, p, kRadius_m));
    start.push_back(expected.back() + 0.001);
  }
  for (const GroundShape shape : {GroundShape::kHeightfield, GroundShape::kTriangleMesh}) {
    for (const bool one_sided : {false, true}) {
      const SphereDropResult drop = DropSpheres(hf, points, start, testing::FastTouchdown(shape, one_sided));
      int under = 0;
      double worst_m = 0.0;
      for (std::size_t i = 0; i < points.size(); ++i) {
        if (drop.z_rest_m[i] < hf.HeightAt(points[i].x(), points[i].y())) ++under;
        worst_m = std::max(worst_m, std::abs(drop.z_rest_m[i] - expected[i]));
      }
      std::printf("%s, %s: %d of %zu spheres under the surface, worst rest error %.1f mm\n",
                  shape == GroundShape::kHeightfield ? "heightfield" : "triangle mesh",
                  one_sided ? "one-sided" : "Bullet's two-sided", under, points.size(), 1e3 * worst_m);
      if (one_sided) {
        EXPECT_EQ(under, 0);
        EXPECT_LT(worst_m, 0.002);
      } else {
        EXPECT_GT(under, 50) << "the artefact this fix is for no longer happens: re-check one_sided_ground_contact.h";
      }
    }
  }
}

TEST(HeightfieldGround, ObjectIsPlacedWithBulletsRecentring) {
  // An off-centre origin and a height range away from zero: docs/bullet.md §9's offset and scaling.
  std::vector<double> heights(5 * 4);
  for (int i = 0; i < 20; ++i) heights[i] = 3.0 + 0.01 * i;
  const Heightfield hf(5, 4, 0.25, {10.0, -7.0}, heights);
  const std::vector<Eigen::Vector2d> points = {{10.001, -6.999}, {10.999, -6.251}, {10.3, -6.6}, {10.9, -6.3}};
  const auto hits = RayCastDown(hf, points);
  for (std::size_t i = 0; i < points.size(); ++i) {
    ASSERT_TRUE(hits[i].has_value());
    EXPECT_NEAR(*hits[i], hf.HeightAt(points[i].x(), points[i].y()), 1e-9);
  }
  // Outside the grid: no ground.
  EXPECT_FALSE(RayCastDown(hf, {{9.0, -7.0}})[0].has_value());
}

TEST(HeightfieldGround, PointsNextToRisersAreMeasuredNotAsserted) {
  // The points the agreement test skips: a sphere touching a one-cell riser ramp. Printed for docs/terrains.md.
  const Heightfield hf = terrains::MakeTerrain({"pyramid_stairs_up", 1.0, {}, 0, 0, 0, ""}, 5).WithoutSteps();
  Rng rng(29);
  std::vector<Eigen::Vector2d> points;
  std::vector<double> expected, start;
  while (points.size() < 100) {
    const double y = rng.Uniform(-3.8, 3.8);  // one draw per statement (argument order is unspecified)
    const Eigen::Vector2d p(rng.Uniform(-3.8, 3.8), y);
    if (LocalMaxSlope(hf, p, kRadius_m + hf.cell_size_m()) <= 1.0) continue;
    points.push_back(p);
    expected.push_back(SphereRestHeight(hf, p, kRadius_m));
    start.push_back(expected.back() + 0.005);
  }
  const SphereDropResult drop = DropSpheres(hf, points, start);
  double max_error = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) max_error = std::max(max_error, std::abs(drop.z_rest_m[i] - expected[i]));
  std::printf("next to 0.23 m risers: %zu spheres, max rest error %.3f mm\n", points.size(), 1e3 * max_error);
  EXPECT_EQ(drop.z_rest_m.size(), points.size());
}

TEST(HeightfieldGround, TriangleMeshAgreesAndCostIsReported) {
  // Same checks on a btBvhTriangleMeshShape of the same triangles, and the step cost of 200 resting spheres on both.
  std::printf("%-20s %-9s %13s %12s %10s %10s\n", "type", "shape", "drop_max_mm", "ray_max_mm", "step_cpu_us", "build_s");
  for (const std::string& type : {std::string("flat"), std::string("random_uniform"), std::string("pyramid_stairs_up")}) {
    SCOPED_TRACE(type);
    const Heightfield hf = terrains::MakeTerrain({type, 0.6, {}, 0, 0, 0, ""}, 5).WithoutSteps();
    for (const GroundShape shape : {GroundShape::kHeightfield, GroundShape::kTriangleMesh}) {
      const Agreement a = Check(hf, shape);
      std::printf("%-20s %-9s %13.4f %12.6f %10.1f %10.3f\n", type.c_str(),
                  shape == GroundShape::kHeightfield ? "hfield" : "mesh", 1e3 * a.max_drop_error_m,
                  1e3 * a.max_ray_error_m, a.step_cpu_us, a.build_cpu_s);
      EXPECT_LT(a.max_drop_error_m, 0.002);
      EXPECT_LT(a.max_ray_error_m, 0.001);
    }
  }
}

}  // namespace
}  // namespace locobench::sim
