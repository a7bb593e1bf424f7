#include "engines/bullet/bullet_world.h"

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <vector>

#ifndef BT_USE_DOUBLE_PRECISION
#error "the bullet engine needs Bullet's double-precision build (pkg-config bullet-float64)"
#endif

namespace slidelab {

namespace {

// Bullet multiplies the two bodies' friction coefficients: the table's 1 leaves the base's as given.
constexpr double kTableFriction = 1.0;
// The weld of the fixed condition is a velocity motor on the base's x joint; this bounds its impulse
// per step far above any force the body can need.
constexpr double kWeldMaxImpulse = 1e9;  // N s
// Mass of the vertical carriage under the rotation-free base (its weight is cancelled by an
// applied force, so the contact carries exactly the body's weight); a fraction of the base keeps the
// Featherstone mass matrix well conditioned.
constexpr double kCarriageMassRatio = 0.1;

btVector3 BoxInertia(double mass, const btVector3& full) {
  return btVector3(mass / 12.0 * (full.y() * full.y() + full.z() * full.z()),
                   mass / 12.0 * (full.x() * full.x() + full.z() * full.z()),
                   mass / 12.0 * (full.x() * full.x() + full.y() * full.y()));
}

btVector3 PlateInertia(const PlanPlate& plate) {
  const double r2 = plate.radius * plate.radius, t2 = plate.thickness * plate.thickness;
  const double across = plate.mass * (3.0 * r2 + t2) / 12.0;
  return btVector3(across, across, 0.5 * plate.mass * r2);
}

}  // namespace

struct BulletWorld::Impl {
  PhysicsPlan plan;
  BulletSettings settings;
  int plates = 0;
  // The rotation-free chain: link 0 a carriage on prismatic z from the fixed root, link 1 the base on
  // prismatic x, links 2.. the plates on prismatic x; the free-rotation body: a floating base, plates
  // from link 0.
  bool floating = false;
  int base_link = 1;
  int first_plate_link = 2;
  double carriage_mass = 0.0;
  double base_start_x = 0.0;

  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::unique_ptr<btBoxShape> table_shape, base_shape;
  std::unique_ptr<btDefaultMotionState> table_motion;
  std::unique_ptr<btRigidBody> table;
  std::unique_ptr<btMultiBody> body;
  std::unique_ptr<btMultiBodyLinkCollider> base_collider;
  std::unique_ptr<btMultiBodyJointMotor> weld;
  btCollisionObject* base_object = nullptr;

  Impl(const PhysicsPlan& p, const BulletSettings& s, double table_start, double table_vel_start);
  ~Impl();
  void Translate(double table_start, double table_vel_start);
  double BasePos() const { return floating ? body->getBasePos().x() : base_start_x + body->getJointPos(base_link); }
  double BaseVel() const { return floating ? body->getBaseVel().x() : body->getJointVel(base_link); }
  WorldState Read(bool with_forces) const;
  void SetFriction(double coefficient);
};

// Bullet stores the combined coefficient in each contact point when it is created, and a point that
// persists keeps it: a new coefficient must be written into the points the manifold already holds.
void BulletWorld::Impl::SetFriction(double coefficient) {
  base_collider->setFriction(coefficient);
  const double combined = coefficient * kTableFriction;  // Bullet's rule: the product of the two
  btDispatcher* d = world->getDispatcher();
  for (int m = 0; m < d->getNumManifolds(); ++m) {
    btPersistentManifold* manifold = d->getManifoldByIndexInternal(m);
    if (manifold->getBody0() != base_object && manifold->getBody1() != base_object) continue;
    for (int c = 0; c < manifold->getNumContacts(); ++c) manifold->getContactPoint(c).m_combinedFriction = combined;
  }
}

BulletWorld::Impl::Impl(const PhysicsPlan& p, const BulletSettings& s, double table_start, double table_vel_start)
    : plan(p), settings(s), plates(static_cast<int>(p.plates.size())) {
  // Box-box pairs through GJK with polyhedral face clipping: it keeps the contact points of a face resting
  // on a face while they are a hair apart (within the breaking threshold), where Bullet's default
  // box-box detector drops them whenever the solver pushes the base out to zero depth, leaving steps
  // without contact.
  dispatcher.registerCollisionCreateFunc(
      BOX_SHAPE_PROXYTYPE, BOX_SHAPE_PROXYTYPE,
      collision_config.getCollisionAlgorithmCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE));
  world = std::make_unique<btMultiBodyDynamicsWorld>(&dispatcher, &broadphase, &solver, &collision_config);
  Translate(table_start, table_vel_start);
}

BulletWorld::Impl::~Impl() {
  if (weld) world->removeMultiBodyConstraint(weld.get());
  if (base_collider) world->removeCollisionObject(base_collider.get());
  if (body) world->removeMultiBody(body.get());
  if (table) world->removeRigidBody(table.get());
}

// The one place where the plan becomes Bullet's bodies, joints, contacts and solver settings.
void BulletWorld::Impl::Translate(double table_start, double table_vel_start) {
  world->setGravity(btVector3(plan.gravity[0], plan.gravity[1], plan.gravity[2]));
  btContactSolverInfo& info = world->getSolverInfo();
  info.m_numIterations = settings.solver_iterations;
  // Two friction directions, so a sticking contact holds along x whatever direction Bullet picks first.
  info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
  info.m_timeStep = plan.step;

  // Table: a kinematic box whose top face is z = 0 (Bullet boxes take half extents).
  table_shape = std::make_unique<btBoxShape>(
      btVector3(0.5 * plan.table_size[0], 0.5 * plan.table_size[1], 0.5 * plan.table_size[2]));
  table_shape->initializePolyhedralFeatures();
  btTransform table_pose;
  table_pose.setIdentity();
  table_pose.setOrigin(btVector3(table_start, 0.0, -0.5 * plan.table_size[2]));
  table_motion = std::make_unique<btDefaultMotionState>(table_pose);
  btRigidBody::btRigidBodyConstructionInfo table_info(0.0, table_motion.get(), table_shape.get());
  table = std::make_unique<btRigidBody>(table_info);
  table->setCollisionFlags(table->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  table->setActivationState(DISABLE_DEACTIVATION);
  table->setFriction(kTableFriction);
  table->setRestitution(0.0);
  world->addRigidBody(table.get());

  const btVector3 base_full(plan.base_size[0], plan.base_size[1], plan.base_size[2]);
  const double base_half_height = 0.5 * plan.base_size[2];
  floating = settings.base_rotation_free && !plan.fixed_base;
  base_link = floating ? -1 : 1;
  first_plate_link = floating ? 0 : 2;
  const int links = plates + (floating ? 0 : 2);
  base_start_x = table_start;
  const btQuaternion identity = btQuaternion::getIdentity();
  if (floating) {
    body = std::make_unique<btMultiBody>(links, plan.base_mass, BoxInertia(plan.base_mass, base_full), false, false);
    body->setBasePos(btVector3(base_start_x, 0.0, base_half_height));
    body->setWorldToBaseRot(identity);
  } else {
    body = std::make_unique<btMultiBody>(links, 0.0, btVector3(0, 0, 0), true, false);
    body->setBasePos(btVector3(base_start_x, 0.0, base_half_height));
    carriage_mass = kCarriageMassRatio * plan.base_mass;
    body->setupPrismatic(0, carriage_mass, BoxInertia(carriage_mass, base_full), -1, identity, btVector3(0, 0, 1),
                         btVector3(0, 0, 0), btVector3(0, 0, 0), true);
    body->setupPrismatic(1, plan.base_mass, BoxInertia(plan.base_mass, base_full), 0, identity, btVector3(1, 0, 0),
                         btVector3(0, 0, 0), btVector3(0, 0, 0), true);
  }
  // Plates: prismatic x from the base, their centres at their heights above the base top.
  for (int i = 0; i < plates; ++i) {
    const PlanPlate& plate = plan.plates[i];
    const btVector3 offset(0.0, 0.0, base_half_height + plate.height);
    body->setupPrismatic(first_plate_link + i, plate.mass, PlateInertia(plate), base_link, identity,
                         btVector3(1, 0, 0), offset, btVector3(0, 0, 0), true);
  }
  body->finalizeMultiDof();
  body->setLinearDamping(0.0);
  body->setAngularDamping(0.0);
  body->setCanSleep(false);
  body->setHasSelfCollision(false);
  // Velocities after finalizeMultiDof, which sizes the state they live in.
  if (floating) body->setBaseVel(btVector3(table_vel_start, 0.0, 0.0));
  else body->setJointVel(base_link, table_vel_start);
  for (int i = 0; i < plates; ++i) {
    body->setJointPos(first_plate_link + i, plan.initial_plate_disp[i]);
    body->setJointVel(first_plate_link + i, 0.0);
  }
  world->addMultiBody(body.get());

  // The base's box collides with the table; no friction anchors (they make a sticking block creep).
  base_shape = std::make_unique<btBoxShape>(0.5 * base_full);
  base_shape->initializePolyhedralFeatures();
  base_collider = std::make_unique<btMultiBodyLinkCollider>(body.get(), base_link);
  base_collider->setCollisionShape(base_shape.get());
  base_collider->setFriction(plan.fixed_base ? 0.0 : plan.static_friction);
  base_collider->setRestitution(0.0);
  base_collider->setCollisionFlags(base_collider->getCollisionFlags() & ~btCollisionObject::CF_HAS_FRICTION_ANCHOR);
  if (floating) body->setBaseCollider(base_collider.get());
  else body->getLink(base_link).m_collider = base_collider.get();
  world->addCollisionObject(base_collider.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
  base_object = base_collider.get();

  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  body->forwardKinematics(scratch_q, scratch_m);
  body->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);

  if (plan.fixed_base) {
    // The weld: the base's x joint driven at the table's velocity with an unbounded motor.
    weld = std::make_unique<btMultiBodyJointMotor>(body.get(), base_link, table_vel_start, kWeldMaxImpulse);
    world->addMultiBodyConstraint(weld.get());
  }
}

WorldState BulletWorld::Impl::Read(bool with_forces) const {
  WorldState state;
  state.base_pos = BasePos();
  state.base_vel = BaseVel();
  state.plate_disp.resize(plates);
  state.plate_vel.resize(plates);
  for (int i = 0; i < plates; ++i) {
    state.plate_disp[i] = body->getJointPos(first_plate_link + i);
    state.plate_vel[i] = body->getJointVel(first_plate_link + i);
  }
  if (!with_forces) return state;
  // Contact impulses of the last step, as forces of the table on the base.
  btVector3 force(0, 0, 0);
  int points = 0;
  const btDispatcher* d = world->getDispatcher();
  for (int m = 0; m < d->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = const_cast<btDispatcher*>(d)->getManifoldByIndexInternal(m);
    const bool base_first = manifold->getBody0() == base_object;
    if (!base_first && manifold->getBody1() != base_object) continue;
    const double sign = base_first ? 1.0 : -1.0;  // Bullet's normal points from body 1 to body 0
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const btManifoldPoint& point = manifold->getContactPoint(c);
      force += sign * (point.m_normalWorldOnB * point.getAppliedImpulse() +
                       point.m_lateralFrictionDir1 * point.m_appliedImpulseLateral1 +
                       point.m_lateralFrictionDir2 * point.m_appliedImpulseLateral2);
      // Touching: the point carried load (the GJK contacts are speculative, a hair apart at rest).
      if (point.getAppliedImpulse() > 0.0) ++points;
    }
  }
  force /= plan.step;
  state.interface_force = force.x();
  state.normal_force = force.z();
  if (weld) state.interface_force += weld->getAppliedImpulse(0) / plan.step;
  state.in_contact = points > 0;
  return state;
}

BulletWorld::BulletWorld(const PhysicsPlan& plan, const BulletSettings& settings, double table_start,
                         double table_vel_start)
    : impl_(std::make_unique<Impl>(plan, settings, table_start, table_vel_start)) {}

BulletWorld::~BulletWorld() = default;

WorldState BulletWorld::Initial() const { return impl_->Read(false); }

double BulletWorld::velocity_clamp() const { return impl_->body->getMaxCoordinateVelocity(); }

WorldState BulletWorld::Step(const StepCommand& command) {
  Impl& m = *impl_;
  // Bullet saves a kinematic body's state once per stepSimulation call: the table's pose at the end
  // of the step, from which Bullet takes the velocity that carries it there.
  btTransform pose;
  pose.setIdentity();
  pose.setOrigin(btVector3(command.table_disp_next, 0.0, -0.5 * m.plan.table_size[2]));
  m.table_motion->setWorldTransform(pose);
  m.SetFriction(command.friction_coefficient);
  if (m.weld) m.weld->setVelocityTarget(command.table_vel);

  m.body->clearForcesAndTorques();
  for (int i = 0; i < m.plates; ++i) m.body->addJointTorque(m.first_plate_link + i, command.plate_force[i]);
  if (!m.floating) {
    // Cancel the carriage's weight: only the base and the plates press on the table.
    const btVector3 g = m.world->getGravity();
    m.body->addLinkForce(0, -m.carriage_mass * g);
  }
  m.world->stepSimulation(m.plan.step, 0, m.plan.step);
  return m.Read(true);
}

}  // namespace slidelab
