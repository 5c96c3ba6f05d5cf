#include "sim/one_sided_ground_contact.h"

#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/CollisionShapes/btTriangleShape.h>
#include <btBulletCollisionCommon.h>

#include <mutex>

namespace locobench::sim {
namespace {

// Stored in the ground object's user index 2 (nothing else in locobench uses it).
constexpr int kWoundOutwardTag = 17;

// Whether p, in the triangle's plane, lies inside the triangle a b c with normal n (not normalised).
bool InsideTriangle(const btVector3& p, const btVector3& a, const btVector3& b, const btVector3& c,
                    const btVector3& n) {
  return (b - a).cross(p - a).dot(n) >= 0 && (c - b).cross(p - b).dot(n) >= 0 && (a - c).cross(p - c).dot(n) >= 0;
}

bool IsMarkedGroundTriangle(const btCollisionObjectWrapper* w) {
  return (w->getCollisionObject()->getCollisionFlags() & btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK) != 0 &&
         w->getCollisionShape()->getShapeType() == TRIANGLE_SHAPE_PROXYTYPE;
}

// Signature fixed by Bullet (ContactAddedCallback). w0 is the manifold's body A, w1 its body B; the contact normal
// points from B to A. The return value is ignored by Bullet.
bool OneSidedGroundContact(btManifoldPoint& cp, const btCollisionObjectWrapper* w0, int, int,
                           const btCollisionObjectWrapper* w1, int, int) {
  const bool ground_is_b = IsMarkedGroundTriangle(w1);
  if (!ground_is_b && !IsMarkedGroundTriangle(w0)) return false;
  const btCollisionObjectWrapper* ground = ground_is_b ? w1 : w0;
  const btCollisionObjectWrapper* other = ground_is_b ? w0 : w1;
  if (other->getCollisionShape()->getShapeType() != SPHERE_SHAPE_PROXYTYPE) return false;

  // The triangle's upward normal in the world (the triangle is in the ground object's frame).
  const auto* triangle = static_cast<const btTriangleShape*>(ground->getCollisionShape());
  const btTransform& X_WG = ground->getWorldTransform();
  const btVector3 v0 = X_WG * triangle->m_vertices1[0];
  const btVector3 v1 = X_WG * triangle->m_vertices1[1];
  const btVector3 v2 = X_WG * triangle->m_vertices1[2];
  btVector3 n_up = (v1 - v0).cross(v2 - v0);
  if (n_up.length2() <= SIMD_EPSILON) return false;
  n_up.normalize();
  const bool wound_outward = ground->getCollisionObject()->getUserIndex2() == kWoundOutwardTag;
  if (!wound_outward && n_up.z() < 0) n_up = -n_up;

  // Normal from the ground to the sphere, as Bullet stored it.
  const btVector3 n_ground_to_sphere = ground_is_b ? cp.m_normalWorldOnB : -cp.m_normalWorldOnB;
  if (n_ground_to_sphere.dot(n_up) >= 0) return false;  // pushes the sphere out: a correct contact

  const btVector3 p_centre = other->getWorldTransform().getOrigin();
  const btScalar depth_of_centre = (v0 - p_centre).dot(n_up);  // > 0: the centre is under the surface
  if (depth_of_centre <= 0) return false;
  if (wound_outward && !InsideTriangle(p_centre + n_up * depth_of_centre, v0, v1, v2, n_up)) return false;
  const btScalar radius = static_cast<const btSphereShape*>(other->getCollisionShape())->getRadius();
  const btVector3 p_surface = p_centre + n_up * depth_of_centre;
  const btVector3 p_sphere_lowest = p_centre - n_up * radius;

  cp.m_normalWorldOnB = ground_is_b ? n_up : -n_up;
  cp.m_distance1 = -(radius + depth_of_centre);
  cp.m_positionWorldOnA = ground_is_b ? p_sphere_lowest : p_surface;
  cp.m_positionWorldOnB = ground_is_b ? p_surface : p_sphere_lowest;
  // Bullet refreshes persistent points from these, in the collision objects' frames (not a compound child's).
  cp.m_localPointA = w0->getCollisionObject()->getWorldTransform().invXform(cp.m_positionWorldOnA);
  cp.m_localPointB = w1->getCollisionObject()->getWorldTransform().invXform(cp.m_positionWorldOnB);
  return true;
}

}  // namespace

void MakeGroundContactsOneSided(btCollisionObject* ground, TriangleSides sides) {
  static std::once_flag installed;
  std::call_once(installed, [] { gContactAddedCallback = OneSidedGroundContact; });
  ground->setCollisionFlags(ground->getCollisionFlags() | btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
  if (sides == TriangleSides::kWoundOutward) ground->setUserIndex2(kWoundOutwardTag);
}

}  // namespace locobench::sim
