// A terrains::Heightfield as Bullet ground: its samples, or for a stepped terrain its exact geometry
// (Heightfield::steps). No Bullet type appears here (bench/ and tests include this header without Bullet's include
// paths); the Bullet side is in heightfield_ground_bullet.h, for sim/*.cc only.
//
// Shape choice (measured, see docs/terrains.md): btHeightfieldTerrainShape for sampled terrain; for exact geometry
// kExactGroundShape. The alternatives stay available for comparison.
//
// The measurement API below (sphere drops, ray casts) builds its own Bullet world, so tests and benchmarks can check
// Bullet against Heightfield::HeightAt without touching Bullet types.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "terrains/heightfield.h"

namespace locobench::sim {

// Owns the Bullet shape, the collision object and a copy of the heights (Bullet reads them in place). Complete in
// heightfield_ground_bullet.h: only a .cc that includes that header can hold and destroy one.
struct HeightfieldGround;

enum class GroundShape {
  kAuto,          // kExactGroundShape for a terrain with exact geometry, else kHeightfield
  kHeightfield,   // sampled: btHeightfieldTerrainShape on the heights (double precision, no copy inside Bullet)
  kTriangleMesh,  // sampled: btBvhTriangleMeshShape, two triangles per cell split as the heightfield shape splits them
  kStepMesh,      // exact: btBvhTriangleMeshShape of the geometry's faces (treads, risers), wound outward
  kStepBoxes,     // exact: btCompoundShape of one box per flat rectangle, reaching 1 m below the lowest cell
};

// What stepped terrains get by default (measured against kStepBoxes, docs/terrains.md).
inline constexpr GroundShape kExactGroundShape = GroundShape::kStepMesh;

// The collision object is placed so that its surface is Heightfield::HeightAt in world coordinates. Its contacts with
// spheres are one-sided (one_sided_ground_contact.h): a foot whose centre gets under the surface is pushed back out,
// not further in as by Bullet's two-sided triangles. `one_sided_contacts` false keeps Bullet's behaviour, for tests.
// The sampled shapes need a terrain without exact geometry (Heightfield::WithoutSteps), the exact ones one with it.
std::unique_ptr<HeightfieldGround> MakeHeightfieldGround(const terrains::Heightfield& heightfield,
                                                         GroundShape shape = GroundShape::kAuto,
                                                         bool one_sided_contacts = true);

struct SphereDropOptions {
  double radius_m = 0.02;     // a Go1 foot
  double mass_kg = 0.06;
  double dt_s = 0.005;        // the physics rate of an episode
  int settle_steps = 100;     // steps before the rest height is read (0.5 s; a 5 mm drop settles in ~10)
  int timed_steps = 50;       // further steps at rest, timed for the step cost
  GroundShape shape = GroundShape::kAuto;
  double initial_down_speed_mps = 0.0;  // a touchdown: > r / dt takes the centre under the surface in one step
  bool one_sided_contacts = true;       // see MakeHeightfieldGround
  bool vertical_only = true;            // false: the spheres also move in x and y (sliding, never rolling)
  Eigen::Vector3d initial_velocity_mps = Eigen::Vector3d::Zero();  // added to the downward speed
};

struct SphereDropResult {
  std::vector<double> z_rest_m;      // centre height after settling, one per sphere [m]
  std::vector<Eigen::Vector3d> p_rest_m;  // centre after settling, one per sphere [m]
  double max_speed_mps = 0.0;        // largest |v_z| after settling (small: the spheres are at rest)
  double build_cpu_s = 0.0;          // CPU time to build the ground shape [s]
  double step_cpu_us = 0.0;          // CPU time of one stepSimulation with all spheres resting [µs]
};

// Drops one sphere per xy from its start height z_start_m (centre), by default moving vertically only (so a sphere on
// a slope stays over its point), never rotating, not colliding with each other; all in one btDiscreteDynamicsWorld.
SphereDropResult DropSpheres(const terrains::Heightfield& heightfield, const std::vector<Eigen::Vector2d>& p_W_xy_m,
                             const std::vector<double>& z_start_m, const SphereDropOptions& options = {});

// Downward ray casts from above the highest point to below the lowest: the hit height, or nullopt for a miss
// (outside the grid).
std::vector<std::optional<double>> RayCastDown(const terrains::Heightfield& heightfield,
                                               const std::vector<Eigen::Vector2d>& p_W_xy_m,
                                               GroundShape shape = GroundShape::kAuto);

// Where a sphere of radius r over (x, y), moving vertically only, comes to rest on the piecewise-linear surface of
// the heightfield: max over the disc |p − c| ≤ r of HeightAt(p) + √(r² − |p − c|²) (a grid search over the disc,
// refined around the best point; error well below 0.01 mm). On flat ground it is HeightAt + r; on a plane of slope s
// it is HeightAt + r·√(1 + s²). The reference for DropSpheres.
double SphereRestHeight(const terrains::Heightfield& heightfield, const Eigen::Vector2d& p_W_xy_m, double radius_m);

}  // namespace locobench::sim
