#include "sim/step_ground.h"

#include <btBulletCollisionCommon.h>

#include "terrains/step_faces.h"

namespace locobench::sim {
namespace {

// Appends the quad p0 p1 p2 p3 (in order around it) as two triangles facing `outward`.
void AddQuad(std::vector<btScalar>* vertices, std::vector<int>* indices, btVector3 p[4], const btVector3& outward) {
  if ((p[1] - p[0]).cross(p[2] - p[0]).dot(outward) < 0) std::swap(p[1], p[3]);
  const int base = static_cast<int>(vertices->size() / 3);
  for (int k = 0; k < 4; ++k) vertices->insert(vertices->end(), {p[k].x(), p[k].y(), p[k].z()});
  indices->insert(indices->end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

}  // namespace

void BuildStepMesh(const terrains::StepGeometry& steps, HeightfieldGround* ground) {
  std::vector<btScalar>& v = ground->vertices_m;
  std::vector<int>& idx = ground->indices;
  for (const terrains::StepTop& t : terrains::StepTops(steps)) {
    btVector3 p[4] = {{t.x0_m, t.y0_m, t.z_m}, {t.x1_m, t.y0_m, t.z_m}, {t.x1_m, t.y1_m, t.z_m}, {t.x0_m, t.y1_m, t.z_m}};
    AddQuad(&v, &idx, p, btVector3(0, 0, 1));
  }
  for (const terrains::StepRiser& r : terrains::StepRisers(steps)) {
    const double sign = r.lower_before ? -1.0 : 1.0;
    btVector3 p[4];
    btVector3 outward;
    if (r.along_x) {  // plane y = at
      p[0] = {r.from_m, r.at_m, r.z_low_m}, p[1] = {r.to_m, r.at_m, r.z_low_m};
      p[2] = {r.to_m, r.at_m, r.z_high_m}, p[3] = {r.from_m, r.at_m, r.z_high_m};
      outward = btVector3(0, sign, 0);
    } else {  // plane x = at
      p[0] = {r.at_m, r.from_m, r.z_low_m}, p[1] = {r.at_m, r.to_m, r.z_low_m};
      p[2] = {r.at_m, r.to_m, r.z_high_m}, p[3] = {r.at_m, r.from_m, r.z_high_m};
      outward = btVector3(sign, 0, 0);
    }
    AddQuad(&v, &idx, p, outward);
  }
  ground->mesh = std::make_unique<btTriangleIndexVertexArray>(
      static_cast<int>(idx.size() / 3), idx.data(), 3 * static_cast<int>(sizeof(int)), static_cast<int>(v.size() / 3),
      v.data(), 3 * static_cast<int>(sizeof(btScalar)));
  ground->shape = std::make_unique<btBvhTriangleMeshShape>(ground->mesh.get(), /*useQuantizedAabbCompression=*/true);
}

void BuildStepBoxes(const terrains::StepGeometry& steps, HeightfieldGround* ground) {
  const double bottom_m = steps.min_height_m() - 1.0;
  auto compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/true);
  for (const terrains::StepTop& t : terrains::StepTops(steps)) {
    const btVector3 half(0.5 * (t.x1_m - t.x0_m), 0.5 * (t.y1_m - t.y0_m), 0.5 * (t.z_m - bottom_m));
    auto box = std::make_unique<btBoxShape>(half);
    box->setMargin(0.0);  // the box's surface is then exactly its extents
    btTransform X;
    X.setIdentity();
    X.setOrigin(btVector3(0.5 * (t.x0_m + t.x1_m), 0.5 * (t.y0_m + t.y1_m), 0.5 * (t.z_m + bottom_m)));
    compound->addChildShape(X, box.get());
    ground->children.push_back(std::move(box));
  }
  ground->shape = std::move(compound);
}

}  // namespace locobench::sim
