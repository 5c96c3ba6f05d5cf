// The Bullet side of HeightfieldGround, for sim/*.cc only (the only room with Bullet's include paths).
#pragma once

#include <btBulletCollisionCommon.h>

#include <memory>
#include <vector>

#include "sim/heightfield_ground.h"

namespace locobench::sim {

struct HeightfieldGround {
  GroundShape kind = GroundShape::kHeightfield;
  // Declaration order is destruction order reversed: the object goes first, then the shape, then the data it reads.
  std::vector<double> heights_m;        // heightfield: Bullet reads data[iy·nx + ix] in place
  std::vector<btScalar> vertices_m;     // mesh: xyz per sample, relative to the object origin
  std::vector<int> indices;             // mesh: 3 per triangle
  std::unique_ptr<btTriangleIndexVertexArray> mesh;
  std::vector<std::unique_ptr<btCollisionShape>> children;  // boxes: the compound's children
  std::unique_ptr<btCollisionShape> shape;
  std::unique_ptr<btCollisionObject> object;
};

// The ground's collision object, for btCollisionWorld::addCollisionObject (and friction/restitution settings).
// The object may be in one world at a time.
btCollisionObject* GroundCollisionObject(HeightfieldGround& ground);

}  // namespace locobench::sim
