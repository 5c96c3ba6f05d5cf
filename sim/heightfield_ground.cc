#include "sim/heightfield_ground.h"

#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <ctime>
#include <cmath>

#include "common/error.h"
#include "common/gravity.h"
#include "sim/heightfield_ground_bullet.h"
#include "sim/one_sided_ground_contact.h"
#include "sim/step_ground.h"

namespace locobench::sim {

btCollisionObject* GroundCollisionObject(HeightfieldGround& ground) { return ground.object.get(); }

namespace {

// Exact geometry, in world coordinates: the object sits at the origin.
std::unique_ptr<HeightfieldGround> MakeStepGround(const terrains::StepGeometry& steps, GroundShape kind,
                                                  bool one_sided_contacts) {
  auto ground = std::make_unique<HeightfieldGround>();
  ground->kind = kind;
  if (kind == GroundShape::kStepMesh) {
    BuildStepMesh(steps, ground.get());
  } else {
    BuildStepBoxes(steps, ground.get());
  }
  ground->object = std::make_unique<btCollisionObject>();
  ground->object->setCollisionShape(ground->shape.get());
  // Boxes are solid (Bullet pushes a sphere out of a box by its nearest face): only the mesh needs the correction.
  if (one_sided_contacts && kind == GroundShape::kStepMesh)
    MakeGroundContactsOneSided(ground->object.get(), TriangleSides::kWoundOutward);
  return ground;
}

}  // namespace

std::unique_ptr<HeightfieldGround> MakeHeightfieldGround(const terrains::Heightfield& hf, GroundShape kind,
                                                         bool one_sided_contacts) {
  if (kind == GroundShape::kAuto) kind = hf.steps() != nullptr ? kExactGroundShape : GroundShape::kHeightfield;
  const bool exact = kind == GroundShape::kStepMesh || kind == GroundShape::kStepBoxes;
  LOCO_DEMAND(exact == (hf.steps() != nullptr),
              exact ? "exact ground needs a terrain with exact geometry"
                    : "sampled ground of a terrain with exact geometry: pass Heightfield::WithoutSteps()");
  if (exact) return MakeStepGround(*hf.steps(), kind, one_sided_contacts);
  auto ground = std::make_unique<HeightfieldGround>();
  ground->kind = kind;
  const int nx = hf.nx();
  const int ny = hf.ny();
  const double cell = hf.cell_size_m();
  const double lo = hf.min_height_m();
  const double hi = hf.max_height_m();
  // Bullet centres the heightfield shape on its AABB (docs/bullet.md §9): x, y about the middle of the grid, z about the
  // middle of [min, max]. Placing the object at that centre puts sample (ix, iy) at origin + (ix, iy)·cell, z = h.
  const Eigen::Vector2d centre = hf.origin_m() + 0.5 * hf.size_m();
  const double z_mid = 0.5 * (lo + hi);
  btTransform X_WG;
  X_WG.setIdentity();
  X_WG.setOrigin(btVector3(centre.x(), centre.y(), z_mid));

  if (kind == GroundShape::kHeightfield) {
    ground->heights_m = hf.heights_m();  // Bullet keeps a pointer: the ground owns the copy
    auto shape = std::make_unique<btHeightfieldTerrainShape>(nx, ny, ground->heights_m.data(), lo, hi, /*upAxis=*/2,
                                                             /*flipQuadEdges=*/false);
    // Grid spacing is 1 unless scaled; z stays in metres.
    shape->setLocalScaling(btVector3(cell, cell, 1.0));
    // Min/max bounds per 16 × 16 chunk: ray casts skip chunks they pass above (built after the scaling is set).
    shape->buildAccelerator();
    ground->shape = std::move(shape);
  } else {
    // Same vertices and the same diagonal as btHeightfieldTerrainShape's default split, (ix+1, iy)–(ix, iy+1),
    // wound counter-clockwise seen from above.
    ground->vertices_m.resize(static_cast<std::size_t>(nx) * ny * 3);
    for (int iy = 0; iy < ny; ++iy) {
      for (int ix = 0; ix < nx; ++ix) {
        const std::size_t v = (static_cast<std::size_t>(iy) * nx + ix) * 3;
        ground->vertices_m[v + 0] = (ix - 0.5 * (nx - 1)) * cell;
        ground->vertices_m[v + 1] = (iy - 0.5 * (ny - 1)) * cell;
        ground->vertices_m[v + 2] = hf.at(ix, iy) - z_mid;
      }
    }
    ground->indices.reserve(static_cast<std::size_t>(nx - 1) * (ny - 1) * 6);
    for (int iy = 0; iy + 1 < ny; ++iy) {
      for (int ix = 0; ix + 1 < nx; ++ix) {
        const int i00 = iy * nx + ix, i10 = i00 + 1, i01 = i00 + nx, i11 = i01 + 1;
        ground->indices.insert(ground->indices.end(), {i00, i10, i01, i10, i11, i01});
      }
    }
    ground->mesh = std::make_unique<btTriangleIndexVertexArray>(
        static_cast<int>(ground->indices.size() / 3), ground->indices.data(), 3 * static_cast<int>(sizeof(int)),
        nx * ny, ground->vertices_m.data(), 3 * static_cast<int>(sizeof(btScalar)));
    ground->shape = std::make_unique<btBvhTriangleMeshShape>(ground->mesh.get(), /*useQuantizedAabbCompression=*/true);
  }
  ground->object = std::make_unique<btCollisionObject>();
  ground->object->setCollisionShape(ground->shape.get());
  ground->object->setWorldTransform(X_WG);
  if (one_sided_contacts) MakeGroundContactsOneSided(ground->object.get(), TriangleSides::kUpIsOut);
  return ground;
}

SphereDropResult DropSpheres(const terrains::Heightfield& hf, const std::vector<Eigen::Vector2d>& p_W_xy_m,
                             const std::vector<double>& z_start_m, const SphereDropOptions& options) {
  LOCO_DEMAND(p_W_xy_m.size() == z_start_m.size(), "one start height per sphere");
  SphereDropResult result;
  const std::clock_t build_start = std::clock();
  std::unique_ptr<HeightfieldGround> ground = MakeHeightfieldGround(hf, options.shape, options.one_sided_contacts);
  result.build_cpu_s = static_cast<double>(std::clock() - build_start) / CLOCKS_PER_SEC;

  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  world.setGravity(btVector3(0, 0, -kDefaultGravity_mps2));
  // Groups: ground 1, spheres 2; spheres collide with the ground only.
  constexpr int kGround = 1, kSphere = 2;
  btCollisionObject* ground_object = GroundCollisionObject(*ground);
  ground_object->setRestitution(0.0);
  world.addCollisionObject(ground_object, kGround, kSphere);

  btSphereShape sphere(options.radius_m);
  btVector3 inertia(0, 0, 0);
  sphere.calculateLocalInertia(options.mass_kg, inertia);
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  bodies.reserve(p_W_xy_m.size());
  for (std::size_t i = 0; i < p_W_xy_m.size(); ++i) {
    btTransform X;
    X.setIdentity();
    X.setOrigin(btVector3(p_W_xy_m[i].x(), p_W_xy_m[i].y(), z_start_m[i]));
    btRigidBody::btRigidBodyConstructionInfo info(options.mass_kg, nullptr, &sphere, inertia);
    info.m_startWorldTransform = X;
    info.m_restitution = 0.0;
    auto body = std::make_unique<btRigidBody>(info);
    // Vertical motion only: a sphere on a slope would otherwise roll away from the point under test. Free spheres
    // slide without rolling: a rolling sphere that hits a riser climbs it on its spin and rolls back.
    if (options.vertical_only) body->setLinearFactor(btVector3(0, 0, 1));
    body->setAngularFactor(btVector3(0, 0, 0));
    body->setActivationState(DISABLE_DEACTIVATION);
    const Eigen::Vector3d& v0 = options.initial_velocity_mps;
    body->setLinearVelocity(btVector3(v0.x(), v0.y(), v0.z() - options.initial_down_speed_mps));
    world.addRigidBody(body.get(), kSphere, kGround);
    bodies.push_back(std::move(body));
  }
  for (int step = 0; step < options.settle_steps; ++step) world.stepSimulation(options.dt_s, 0);
  result.z_rest_m.reserve(bodies.size());
  for (const auto& body : bodies) {
    const btVector3& p = body->getWorldTransform().getOrigin();
    result.z_rest_m.push_back(p.z());
    result.p_rest_m.emplace_back(p.x(), p.y(), p.z());
    result.max_speed_mps = std::max(result.max_speed_mps, std::abs(body->getLinearVelocity().z()));
  }
  // CPU time, not wall time: on a shared machine wall time mostly measures the neighbours.
  const std::clock_t timed_start = std::clock();
  for (int step = 0; step < options.timed_steps; ++step) world.stepSimulation(options.dt_s, 0);
  if (options.timed_steps > 0)
    result.step_cpu_us = 1e6 * static_cast<double>(std::clock() - timed_start) / CLOCKS_PER_SEC / options.timed_steps;

  for (const auto& body : bodies) world.removeRigidBody(body.get());
  world.removeCollisionObject(ground_object);
  return result;
}

std::vector<std::optional<double>> RayCastDown(const terrains::Heightfield& hf,
                                               const std::vector<Eigen::Vector2d>& p_W_xy_m, GroundShape shape) {
  std::unique_ptr<HeightfieldGround> ground = MakeHeightfieldGround(hf, shape);
  btCollisionObject* object = GroundCollisionObject(*ground);
  const double z_from = hf.max_height_m() + 1.0;
  const double z_to = hf.min_height_m() - 1.0;
  std::vector<std::optional<double>> hits;
  hits.reserve(p_W_xy_m.size());
  for (const Eigen::Vector2d& p : p_W_xy_m) {
    const btVector3 from(p.x(), p.y(), z_from), to(p.x(), p.y(), z_to);
    btCollisionWorld::ClosestRayResultCallback callback(from, to);
    btTransform X_from, X_to;
    X_from.setIdentity();
    X_from.setOrigin(from);
    X_to.setIdentity();
    X_to.setOrigin(to);
    // A single-object query: no world, no broadphase.
    btCollisionWorld::rayTestSingle(X_from, X_to, object, object->getCollisionShape(), object->getWorldTransform(),
                                    callback);
    hits.push_back(callback.hasHit() ? std::optional<double>(callback.m_hitPointWorld.z()) : std::nullopt);
  }
  return hits;
}

double SphereRestHeight(const terrains::Heightfield& hf, const Eigen::Vector2d& c, double r) {
  // f(p) = h(p) + √(r² − |p − c|²) over the disc; coarse grid, then zoom in around the best point.
  auto f = [&](double x, double y) {
    const double d2 = (x - c.x()) * (x - c.x()) + (y - c.y()) * (y - c.y());
    if (d2 > r * r) return -1e300;
    return hf.HeightAt(x, y) + std::sqrt(r * r - d2);
  };
  constexpr int kHalf = 24;
  double best = f(c.x(), c.y());
  Eigen::Vector2d best_p = c;
  double spacing = r / kHalf;
  Eigen::Vector2d centre = c;
  for (int round = 0; round < 5; ++round) {
    for (int i = -kHalf; i <= kHalf; ++i) {
      for (int j = -kHalf; j <= kHalf; ++j) {
        const double x = centre.x() + i * spacing, y = centre.y() + j * spacing;
        const double v = f(x, y);
        if (v > best) best = v, best_p = {x, y};
      }
    }
    centre = best_p;
    spacing /= 8.0;
  }
  return best;
}

}  // namespace locobench::sim
