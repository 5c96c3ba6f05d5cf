#include "sim/world.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "robots/kinematics.h"
#include "sim/multibody_builder.h"
#include "sim/heightfield_ground.h"
#include "sim/heightfield_ground_bullet.h"

namespace locobench::sim {

// Contact manifolds and collision algorithms kept in Bullet's pools (see Build).
constexpr int kPoolSize = 64;

struct World::Impl {
  const robots::RobotModel& model;
  const terrains::Heightfield* terrain;
  WorldConfig config;

  // Declaration order is destruction order in reverse: the world goes before what it points to.
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btStaticPlaneShape> plane_shape;
  std::unique_ptr<btCollisionObject> plane_object;
  std::unique_ptr<HeightfieldGround> heightfield_ground;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  MultiBodyParts parts;

  robots::RobotState state;
  int ground_contact_points = 0;
  std::vector<Eigen::Isometry3d> X_WL;
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;

  Impl(const robots::RobotModel& m, const terrains::Heightfield* t, const WorldConfig& c)
      : model(m), terrain(t), config(c) {}

  ~Impl() {
    if (!world) return;
    for (auto& limit : parts.limits) world->removeMultiBodyConstraint(limit.get());
    for (auto& collider : parts.colliders) {
      if (collider) world->removeCollisionObject(collider.get());
    }
    if (parts.body) world->removeMultiBody(parts.body.get());
    if (plane_object) world->removeCollisionObject(plane_object.get());
    if (heightfield_ground) world->removeCollisionObject(GroundCollisionObject(*heightfield_ground));
    world.reset();
  }

  void Build() {
    // Bullet's defaults pre-allocate (and zero) 4096 contact manifolds and collision algorithms, about 6.4 MB per
    // world; one legged robot on its ground uses a few dozen. Pools that run out fall back to the heap, so the sizes
    // change no result, only the cost of building a world for every episode.
    btDefaultCollisionConstructionInfo pools;
    pools.m_defaultMaxPersistentManifoldPoolSize = kPoolSize;
    pools.m_defaultMaxCollisionAlgorithmPoolSize = kPoolSize;
    collision_config = std::make_unique<btDefaultCollisionConfiguration>(pools);
    dispatcher = std::make_unique<btCollisionDispatcher>(collision_config.get());
    broadphase = std::make_unique<btDbvtBroadphase>();
    solver = std::make_unique<btMultiBodyConstraintSolver>();
    world = std::make_unique<btMultiBodyDynamicsWorld>(dispatcher.get(), broadphase.get(), solver.get(),
                                                       collision_config.get());
    world->setGravity(btVector3(0.0, 0.0, -config.gravity_mps2));
    world->getSolverInfo().m_numIterations = config.solver_iterations;

    btCollisionObject* ground = nullptr;
    if (terrain == nullptr) {
      plane_shape = std::make_unique<btStaticPlaneShape>(btVector3(0.0, 0.0, 1.0), 0.0);
      plane_object = std::make_unique<btCollisionObject>();
      plane_object->setCollisionShape(plane_shape.get());
      ground = plane_object.get();
    } else {
      heightfield_ground = MakeHeightfieldGround(*terrain, config.ground_shape);
      ground = GroundCollisionObject(*heightfield_ground);
    }
    // Bullet multiplies the friction of the two bodies in contact (docs/bullet.md §10): the robot's is 1, the ground's
    // is the configured coefficient.
    ground->setFriction(config.friction);
    ground->setRestitution(0.0);
    world->addCollisionObject(ground, kGroundGroup, -1);
    parts = BuildMultiBody(model, 1.0, config.added_base_mass_kg, world.get());
  }

  void Place(const InitialState& initial) {
    btMultiBody* body = parts.body.get();
    const Eigen::VectorXd q = initial.q.size() == 0 ? model.config().default_q : initial.q;
    const Eigen::VectorXd qd = initial.qd.size() == 0 ? Eigen::VectorXd::Zero(model.nq()) : initial.qd;
    LOCO_DEMAND(q.size() == model.nq() && qd.size() == model.nq(), "initial q or qd has the wrong size");
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    X_WB.linear() = initial.R_WB.normalized().toRotationMatrix();
    X_WB.translation() = initial.p_WB;
    const Eigen::Isometry3d X_WK = X_WB * parts.frames[0].X_LK;
    body->setBaseWorldTransform(ToBt(X_WK));
    const Eigen::Vector3d v_WK = initial.v_WB_W + initial.w_WB_W.cross(X_WK.translation() - X_WB.translation());
    body->setBaseVel(ToBt(v_WK));
    body->setBaseOmega(ToBt(initial.w_WB_W));
    for (const robots::Joint& joint : model.joints()) {
      body->setJointPos(joint.child_link - 1, q[joint.q_index]);
      body->setJointVel(joint.child_link - 1, qd[joint.q_index]);
    }
    state = robots::RobotState{};
    state.tau = Eigen::VectorXd::Zero(model.nq());
    ReadState();
  }

  void ApplyTorque(const Eigen::VectorXd& tau_requested) {
    LOCO_DEMAND(tau_requested.size() == model.nq(), "tau has the wrong size");
    const Eigen::VectorXd& limit = model.config().effort_limit;
    state.tau = tau_requested.cwiseMax(-limit).cwiseMin(limit);
    btMultiBody* body = parts.body.get();
    // addJointTorque is cleared after every internal step (docs/bullet.md §3): apply, then take exactly one step.
    for (const robots::Joint& joint : model.joints()) body->addJointTorque(joint.child_link - 1, state.tau[joint.q_index]);
    world->stepSimulation(config.dt_s, 0, config.dt_s);
    state.time_s += config.dt_s;
    ReadState();
  }

  void ReadState() {
    btMultiBody* body = parts.body.get();
    // forwardKinematics fills each link's m_cachedWorldTransform; the colliders follow it.
    body->forwardKinematics(scratch_q, scratch_m);
    body->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);
    const size_t num_links = model.links().size();
    X_WL.resize(num_links);
    X_WL[0] = ToEigen(body->getBaseWorldTransform()) * parts.frames[0].X_LK.inverse();
    for (size_t i = 1; i < num_links; ++i) {
      X_WL[i] = ToEigen(body->getLink(static_cast<int>(i) - 1).m_cachedWorldTransform) *
                parts.frames[i].X_LK.inverse();
    }
    const Eigen::Isometry3d& X_WB = X_WL[0];
    state.p_WB = X_WB.translation();
    state.R_WB = Eigen::Quaterniond(X_WB.linear()).normalized();
    state.w_WB_W = ToEigen(body->getBaseOmega());
    const Eigen::Vector3d p_WK = ToEigen(body->getBaseWorldTransform().getOrigin());
    state.v_WB_W = ToEigen(body->getBaseVel()) + state.w_WB_W.cross(state.p_WB - p_WK);
    state.v_WB_B = X_WB.linear().transpose() * state.v_WB_W;
    state.w_WB_B = X_WB.linear().transpose() * state.w_WB_W;
    state.q.resize(model.nq());
    state.qd.resize(model.nq());
    for (const robots::Joint& joint : model.joints()) {
      state.q[joint.q_index] = body->getJointPos(joint.child_link - 1);
      state.qd[joint.q_index] = body->getJointVel(joint.child_link - 1);
    }
    for (int foot = 0; foot < 4; ++foot) {
      const int frame = model.foot_frame(foot);
      if (frame < 0) continue;
      const Eigen::Vector3d p_WF = robots::FramePose(model, X_WL, frame).translation();
      const Eigen::Matrix3Xd J = robots::FramePositionJacobian(model, X_WL, frame);
      state.p_WF[static_cast<size_t>(foot)] = p_WF;
      state.v_WF[static_cast<size_t>(foot)] = state.v_WB_W + state.w_WB_W.cross(p_WF - state.p_WB) + J * state.qd;
    }
    ReadContacts();
  }

  void ReadContacts() {
    state.foot_normal_force_N = {0.0, 0.0, 0.0, 0.0};
    state.links_in_ground_contact.clear();
    ground_contact_points = 0;
    btDispatcher* contacts = world->getDispatcher();
    for (int m = 0; m < contacts->getNumManifolds(); ++m) {
      const btPersistentManifold* manifold = contacts->getManifoldByIndexInternal(m);
      const auto* collider0 = btMultiBodyLinkCollider::upcast(manifold->getBody0());
      const auto* collider1 = btMultiBodyLinkCollider::upcast(manifold->getBody1());
      if ((collider0 == nullptr) == (collider1 == nullptr)) continue;  // robot–ground pairs only
      const bool robot_is_0 = collider0 != nullptr;
      const btMultiBodyLinkCollider* collider = robot_is_0 ? collider0 : collider1;
      const size_t link = static_cast<size_t>(collider->m_link + 1);
      const std::vector<int>& child_foot = parts.collider_info[link].child_foot;
      for (int p = 0; p < manifold->getNumContacts(); ++p) {
        const btManifoldPoint& point = manifold->getContactPoint(p);
        const double force_N = point.getAppliedImpulse() / config.dt_s;
        // A point is a contact when the solver pushed on it or the shapes touch.
        if (force_N <= 0.0 && point.getDistance() > 1e-4) continue;
        ++ground_contact_points;
        const int child = robot_is_0 ? point.m_index0 : point.m_index1;
        const int foot = (child >= 0 && static_cast<size_t>(child) < child_foot.size())
                             ? child_foot[static_cast<size_t>(child)]
                             : -1;
        if (foot >= 0) {
          state.foot_normal_force_N[static_cast<size_t>(foot)] += std::max(force_N, 0.0);
        } else if (std::find(state.links_in_ground_contact.begin(), state.links_in_ground_contact.end(),
                             static_cast<int>(link)) == state.links_in_ground_contact.end()) {
          state.links_in_ground_contact.push_back(static_cast<int>(link));
        }
      }
    }
    std::sort(state.links_in_ground_contact.begin(), state.links_in_ground_contact.end());
  }
};

namespace {

InitialState DefaultSpawn(const robots::RobotModel& model) {
  InitialState initial;
  initial.p_WB.z() = model.config().spawn_base_height_m;
  return initial;
}

}  // namespace

World::World(const robots::RobotModel& model, const terrains::Heightfield* terrain, const WorldConfig& config,
             const InitialState& initial)
    : impl_(std::make_unique<Impl>(model, terrain, config)) {
  LOCO_DEMAND(config.dt_s > 0.0, "dt must be positive");
  impl_->Build();
  impl_->Place(initial);
}

World::World(const robots::RobotModel& model, const terrains::Heightfield* terrain, const WorldConfig& config)
    : World(model, terrain, config, DefaultSpawn(model)) {}

World::~World() = default;

void World::Reset(const InitialState& initial) {
  auto fresh = std::make_unique<Impl>(impl_->model, impl_->terrain, impl_->config);
  fresh->Build();
  fresh->Place(initial);
  impl_ = std::move(fresh);
}

void World::StepTorque(const Eigen::VectorXd& tau) { impl_->ApplyTorque(tau); }

void World::StepPd(const Eigen::VectorXd& q_target, const Eigen::VectorXd& kp, const Eigen::VectorXd& kd,
                   const Eigen::VectorXd& tau_ff) {
  const robots::RobotState& s = impl_->state;
  impl_->ApplyTorque(kp.cwiseProduct(q_target - s.q) - kd.cwiseProduct(s.qd) + tau_ff);
}

void World::SetBaseVelocity(const Eigen::Vector3d& v_WB_W, const Eigen::Vector3d& w_WB_W) {
  btMultiBody* body = impl_->parts.body.get();
  const Eigen::Vector3d p_WK = ToEigen(body->getBaseWorldTransform().getOrigin());
  body->setBaseVel(ToBt(Eigen::Vector3d(v_WB_W + w_WB_W.cross(p_WK - impl_->state.p_WB))));
  body->setBaseOmega(ToBt(w_WB_W));
  impl_->ReadState();
}

const robots::RobotState& World::state() const { return impl_->state; }
const std::vector<Eigen::Isometry3d>& World::link_poses() const { return impl_->X_WL; }
int World::ground_contact_points() const { return impl_->ground_contact_points; }
const robots::RobotModel& World::model() const { return impl_->model; }
const WorldConfig& World::config() const { return impl_->config; }

Eigen::MatrixXd World::JointInverseInertia() const {
  btMultiBody* body = impl_->parts.body.get();
  const int num_dofs = 6 + body->getNumDofs();
  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_v;
  btAlignedObjectArray<btMatrix3x3> scratch_m;
  // The articulated-body inertias of the current configuration, which calcAccelerationDeltasMultiDof reads; with dt 0
  // the pass changes no velocity. Bullet's vectors are (ω̇ of the base, v̇ of the base, the joints' q̈).
  body->computeAccelerationsArticulatedBodyAlgorithmMultiDof(0.0, scratch_r, scratch_v, scratch_m, false, false, false);
  const robots::RobotModel& model = impl_->model;
  Eigen::MatrixXd W(model.nq(), model.nq());
  std::vector<btScalar> force(static_cast<size_t>(num_dofs)), accel(static_cast<size_t>(num_dofs));
  for (const robots::Joint& column : model.joints()) {
    std::fill(force.begin(), force.end(), 0.0);
    force[static_cast<size_t>(6 + body->getLink(column.child_link - 1).m_dofOffset)] = 1.0;
    body->calcAccelerationDeltasMultiDof(force.data(), accel.data(), scratch_r, scratch_v);
    for (const robots::Joint& row : model.joints()) {
      W(row.q_index, column.q_index) = accel[static_cast<size_t>(6 + body->getLink(row.child_link - 1).m_dofOffset)];
    }
  }
  return W;
}

}  // namespace locobench::sim
