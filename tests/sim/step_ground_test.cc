// Exact stepped ground in Bullet (sim/step_ground.h) against the geometry it was built from: vertical risers,
// treads at their height, ray casts on HeightAt, fast touchdowns not trapped, and the same results run after run.
// Both candidate shapes (a mesh of the faces, a compound of boxes) are checked; the heightfield of the same stairs is
// measured beside them (printed: the figures in docs/terrains.md come from here; no timing is asserted).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/heightfield_ground.h"
#include "common/random.h"
#include "terrains/terrain_registry.h"
#include "touchdown_options.h"

namespace locobench::sim {
namespace {

using terrains::Heightfield;

constexpr double kRadius_m = 0.02;
const GroundShape kExactShapes[] = {GroundShape::kStepMesh, GroundShape::kStepBoxes};

const char* Name(GroundShape shape) {
  switch (shape) {
    case GroundShape::kStepMesh: return "step mesh";
    case GroundShape::kStepBoxes: return "step boxes";
    case GroundShape::kHeightfield: return "heightfield";
    default: return "other";
  }
}

// stairs_straight, 0.10 m risers (taller than a foot's radius: a sphere cannot roll over them).
Heightfield Stairs() { return terrains::MakeTerrain({"stairs_straight", 0.0, {{"step_height_m", 0.10}}, 0, 0, 0, ""}, 0); }
constexpr double kFirstRiser_m = 1.0;

// Spheres on the tread before the first riser, 5 mm from it, sent at it along +x (sliding: friction 0.25 takes
// 1.8 cm of a 0.3 m/s start); where they stop.
std::vector<double> SendAgainstRiser(const Heightfield& hf, GroundShape shape, double speed_mps) {
  std::vector<Eigen::Vector2d> points;
  std::vector<double> start;
  for (int i = 0; i < 10; ++i) {
    points.emplace_back(kFirstRiser_m - kRadius_m - 0.005, -3.0 + 0.6 * i);
    start.push_back(kRadius_m + 1e-4);
  }
  SphereDropOptions options;
  options.shape = shape;
  options.vertical_only = false;
  options.initial_velocity_mps = Eigen::Vector3d(speed_mps, 0.0, 0.0);
  options.settle_steps = 200;
  options.timed_steps = 0;
  const SphereDropResult drop = DropSpheres(hf, points, start, options);
  std::vector<double> x;
  for (const Eigen::Vector3d& p : drop.p_rest_m) x.push_back(p.x());
  return x;
}

TEST(StepGround, RiserFacesAreVertical) {
  const Heightfield hf = Stairs();
  for (const double speed : {0.3, 6.0}) {
    for (const GroundShape shape : kExactShapes) {
      SCOPED_TRACE(std::string(Name(shape)) + " at " + std::to_string(speed) + " m/s");
      double worst_m = 0.0, deepest_m = -1.0;
      for (const double x : SendAgainstRiser(hf, shape, speed)) {
        worst_m = std::max(worst_m, std::abs(x - (kFirstRiser_m - kRadius_m)));
        deepest_m = std::max(deepest_m, x - (kFirstRiser_m - kRadius_m));
      }
      std::printf("%s, %.1f m/s at a 0.10 m riser: worst |x − (riser − r)| %.3f mm, deepest %.3f mm\n", Name(shape),
                  speed, 1e3 * worst_m, 1e3 * deepest_m);
      // Slow: stopped against the riser, not short of it (as on a ramp). Fast (3 cm per step, more than the radius):
      // pushed back out, never through the riser (it may bounce off).
      if (speed < 1.0) {
        EXPECT_LT(worst_m, 0.001);
      }
      EXPECT_LT(deepest_m, 0.001);
    }
    double worst_hf_m = 0.0;
    for (const double x : SendAgainstRiser(hf.WithoutSteps(), GroundShape::kHeightfield, speed))
      worst_hf_m = std::max(worst_hf_m, std::abs(x - (kFirstRiser_m - kRadius_m)));
    std::printf("heightfield (0.02 m cells), %.1f m/s: worst |x − (riser − r)| %.1f mm\n", speed, 1e3 * worst_hf_m);
  }
}

// Random points over the flights (0.2 m from the tile's sides), some next to risers.
std::vector<Eigen::Vector2d> Points(int count, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < count; ++i) {
    // One draw per statement (argument order is unspecified: GCC and clang differ); y first, as measured.
    const double y = rng.Uniform(-3.8, 3.8);
    points.emplace_back(rng.Uniform(0.5, 9.0), y);
  }
  return points;
}

double DistanceToRiser(double x) {
  double d = 1e9;
  for (int k = 0; k < 8; ++k) {
    d = std::min(d, std::abs(x - (kFirstRiser_m + 0.31 * k)));
    d = std::min(d, std::abs(x - (kFirstRiser_m + 7 * 0.31 + 2.0 + 0.31 * k)));
  }
  return d;
}

TEST(StepGround, SpheresRestOnTreadsAndRaysHitTheGeometry) {
  const Heightfield hf = Stairs();
  const auto points = Points(200, 7);
  std::vector<double> expected, start;
  for (const auto& p : points) {
    expected.push_back(SphereRestHeight(hf, p, kRadius_m));
    start.push_back(expected.back() + 0.005);
  }
  for (const GroundShape shape : kExactShapes) {
    SCOPED_TRACE(Name(shape));
    const SphereDropResult drop = DropSpheres(hf, points, start, {kRadius_m, 0.06, 0.005, 100, 50, shape});
    double tread_worst_m = 0.0, edge_worst_m = 0.0;
    int on_treads = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (DistanceToRiser(points[i].x()) > kRadius_m + 1e-3) {
        ++on_treads;
        tread_worst_m = std::max(tread_worst_m, std::abs(drop.z_rest_m[i] - kRadius_m - hf.HeightAt(points[i].x(), points[i].y())));
      } else {
        edge_worst_m = std::max(edge_worst_m, std::abs(drop.z_rest_m[i] - expected[i]));
      }
    }
    const auto hits = RayCastDown(hf, points, shape);
    double ray_worst_m = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      ASSERT_TRUE(hits[i].has_value());
      ray_worst_m = std::max(ray_worst_m, std::abs(*hits[i] - hf.HeightAt(points[i].x(), points[i].y())));
    }
    std::printf("%s: %d spheres on treads, worst %.4f mm; %zu on nosings, worst %.4f mm; rays worst %.6f mm; "
                "step %.0f us for 200 spheres\n",
                Name(shape), on_treads, 1e3 * tread_worst_m, points.size() - on_treads, 1e3 * edge_worst_m,
                1e3 * ray_worst_m, drop.step_cpu_us);
    EXPECT_GT(on_treads, 150);
    EXPECT_LT(tread_worst_m, 1e-4);
    EXPECT_LT(edge_worst_m, 1e-3);
    EXPECT_LT(ray_worst_m, 1e-6);
    EXPECT_LT(drop.max_speed_mps, 1e-3);
  }
}

// A 2 cm sphere at 6 m/s moves 3 cm per 5 ms step: its centre lands under the tread. Anywhere on the stairs,
// nosings included, it must end on the surface, not under it.
TEST(StepGround, FastTouchdownIsPushedOutNotThrough) {
  const Heightfield hf = Stairs();
  const auto points = Points(100, 11);
  std::vector<double> start;
  for (const auto& p : points) start.push_back(SphereRestHeight(hf, p, kRadius_m) + 0.001);
  for (const GroundShape shape : kExactShapes) {
    for (const bool one_sided : {false, true}) {
      const SphereDropResult drop = DropSpheres(hf, points, start, testing::FastTouchdown(shape, one_sided));
      int under = 0;
      double farthest_from_riser_m = 0.0;  // of the trapped ones
      for (std::size_t i = 0; i < points.size(); ++i) {
        // Under: the centre below the surface right under it (a sphere that slid off a nosing rests on the tread
        // below, which is on the surface).
        if (drop.z_rest_m[i] < hf.HeightAt(points[i].x(), points[i].y()) + kRadius_m - 1e-3) {
          ++under;
          farthest_from_riser_m = std::max(farthest_from_riser_m, DistanceToRiser(points[i].x()));
        }
      }
      std::printf("%s, %s: %d of %zu spheres under the surface (trapped ones at most %.1f mm from a riser)\n",
                  Name(shape), one_sided ? "one-sided" : "Bullet's two-sided", under, points.size(),
                  1e3 * farthest_from_riser_m);
      if (shape == GroundShape::kStepMesh) {
        if (one_sided) {
          EXPECT_EQ(under, 0);
        } else {
          EXPECT_GT(under, 50) << "the artefact one_sided_ground_contact.h is for no longer happens";
        }
      } else {
        // Boxes need no correction (Bullet pushes a sphere out of a box through its nearest face), but where a foot's
        // centre gets into a box nearer its side than its top, that nearest face is a riser's hidden lower part and
        // the sphere is pushed sideways under the neighbouring tread: why the mesh is the default.
        EXPECT_GT(under, 0) << "boxes no longer trap fast touchdowns: re-measure the choice in docs/terrains.md";
      }
    }
  }
}

TEST(StepGround, SameInputsSameRestingPlaces) {
  const Heightfield hf = terrains::MakeTerrain({"pyramid_stairs_up", 0.5, {}, 0, 0, 0, ""}, 0);
  Rng rng(5);
  std::vector<Eigen::Vector2d> points;
  std::vector<double> start;
  for (int i = 0; i < 50; ++i) {
    const double y = rng.Uniform(-3.8, 3.8);  // one draw per statement (argument order is unspecified)
    points.emplace_back(rng.Uniform(-3.8, 3.8), y);
    start.push_back(hf.HeightAt(points.back().x(), points.back().y()) + 0.1);
  }
  SphereDropOptions options;
  options.vertical_only = false;
  options.initial_velocity_mps = Eigen::Vector3d(0.7, -0.4, 0.0);
  options.timed_steps = 0;
  const SphereDropResult a = DropSpheres(hf, points, start, options);
  const SphereDropResult b = DropSpheres(hf, points, start, options);
  for (std::size_t i = 0; i < points.size(); ++i) {
    ASSERT_EQ(a.p_rest_m[i].x(), b.p_rest_m[i].x());
    ASSERT_EQ(a.p_rest_m[i].y(), b.p_rest_m[i].y());
    ASSERT_EQ(a.p_rest_m[i].z(), b.p_rest_m[i].z());
  }
}

}  // namespace
}  // namespace locobench::sim
