// RobotModel → btMultiBody. Internal to sim/ (includes Bullet).
#pragma once

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "robots/robot_model.h"

namespace locobench::sim {

// Collision filter groups: the robot collides with the ground only (no self-collision, as in legged_gym's Go1 setup
// with self_collisions off); the ground collides with everything.
inline constexpr int kGroundGroup = 1;
inline constexpr int kRobotGroup = 2;

// What one model link became in Bullet. Bullet places a link's frame at its centre of mass on its principal axes
// ("K"); X_LK maps it back to the URDF link frame L.
struct BodyFrames {
  Eigen::Isometry3d X_LK = Eigen::Isometry3d::Identity();
  Eigen::Vector3d principal_inertia = Eigen::Vector3d::Zero();
};

// Role of each collision child shape, for contact read-out: the foot (0–3) it belongs to, or -1.
struct ColliderInfo {
  int link = -1;                  // RobotModel link index
  std::vector<int> child_foot;    // per compound child: foot index or -1
};

struct MultiBodyParts {
  std::unique_ptr<btMultiBody> body;
  std::vector<BodyFrames> frames;                                   // per model link
  std::vector<std::unique_ptr<btCollisionShape>> shapes;            // owned child shapes and compounds
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;  // per model link (may be null: no geometry)
  std::vector<ColliderInfo> collider_info;                          // per model link
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;
};

BodyFrames ComputeBodyFrames(const robots::Link& link);

// Builds the multibody (zero damping, no velocity clamp, gyro term on), its colliders and joint-limit constraints,
// and adds them all to `world`. friction is set on every robot collider.
// added_base_mass_kg goes on the base body (domain randomisation).
MultiBodyParts BuildMultiBody(const robots::RobotModel& model, double friction, double added_base_mass_kg,
                              btMultiBodyDynamicsWorld* world);

inline btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d ToEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
btTransform ToBt(const Eigen::Isometry3d& X);
Eigen::Isometry3d ToEigen(const btTransform& X);

}  // namespace locobench::sim
