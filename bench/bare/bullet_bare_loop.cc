// Bullet's bare loop: the adapter's Featherstone chain (engines/bullet/bullet_world.cc: a carriage on
// prismatic z, the base on prismatic x, the plates on prismatic x, the kinematic table box, box-box
// through GJK with polyhedral clipping, two friction directions, no anchors), stepped with Bullet's
// calls only. The rotation-free base, as the study runs it.
#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <stdexcept>
#include <vector>

#include "bare_loop.h"
#include "engines/bullet/bullet_settings.h"

namespace slidelab {

namespace {

btVector3 BoxInertia(double mass, const btVector3& full) {
  return btVector3(mass / 12.0 * (full.y() * full.y() + full.z() * full.z()),
                   mass / 12.0 * (full.x() * full.x() + full.z() * full.z()),
                   mass / 12.0 * (full.x() * full.x() + full.y() * full.y()));
}

BareEnd RunBullet(const BareInput& in, int iterations) {
  const PhysicsPlan& plan = in.plan;
  const int n = static_cast<int>(plan.plates.size());
  const double h = plan.step;
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  dispatcher.registerCollisionCreateFunc(
      BOX_SHAPE_PROXYTYPE, BOX_SHAPE_PROXYTYPE,
      config.getCollisionAlgorithmCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE));
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  world.setGravity(btVector3(plan.gravity[0], plan.gravity[1], plan.gravity[2]));
  world.getSolverInfo().m_numIterations = iterations;
  world.getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
  world.getSolverInfo().m_timeStep = h;

  const double table_z = -0.5 * plan.table_size[2];
  btBoxShape table_shape(btVector3(0.5 * plan.table_size[0], 0.5 * plan.table_size[1], 0.5 * plan.table_size[2]));
  table_shape.initializePolyhedralFeatures();
  btTransform pose;
  pose.setIdentity();
  pose.setOrigin(btVector3(in.table_pos[0], 0.0, table_z));
  btDefaultMotionState table_motion(pose);
  btRigidBody table(btRigidBody::btRigidBodyConstructionInfo(0.0, &table_motion, &table_shape));
  table.setCollisionFlags(table.getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  table.setActivationState(DISABLE_DEACTIVATION);
  table.setFriction(1.0);
  table.setRestitution(0.0);
  world.addRigidBody(&table);

  const btVector3 base_full(plan.base_size[0], plan.base_size[1], plan.base_size[2]);
  const double base_half = 0.5 * plan.base_size[2];
  const double carriage_mass = 0.1 * plan.base_mass;
  const btQuaternion identity = btQuaternion::getIdentity();
  btMultiBody body(n + 2, 0.0, btVector3(0, 0, 0), true, false);
  body.setBasePos(btVector3(in.table_pos[0], 0.0, base_half));
  body.setupPrismatic(0, carriage_mass, BoxInertia(carriage_mass, base_full), -1, identity, btVector3(0, 0, 1),
                      btVector3(0, 0, 0), btVector3(0, 0, 0), true);
  body.setupPrismatic(1, plan.base_mass, BoxInertia(plan.base_mass, base_full), 0, identity, btVector3(1, 0, 0),
                      btVector3(0, 0, 0), btVector3(0, 0, 0), true);
  for (int i = 0; i < n; ++i) {
    const PlanPlate& p = plan.plates[i];
    const double r2 = p.radius * p.radius, t2 = p.thickness * p.thickness;
    const double across = p.mass * (3.0 * r2 + t2) / 12.0;
    body.setupPrismatic(2 + i, p.mass, btVector3(across, across, 0.5 * p.mass * r2), 1, identity, btVector3(1, 0, 0),
                        btVector3(0.0, 0.0, base_half + p.height), btVector3(0, 0, 0), true);
  }
  body.finalizeMultiDof();
  body.setLinearDamping(0.0);
  body.setAngularDamping(0.0);
  body.setCanSleep(false);
  body.setHasSelfCollision(false);
  body.setJointVel(1, (in.table_pos[1] - in.table_pos[0]) / h);
  for (int i = 0; i < n; ++i) {
    body.setJointPos(2 + i, plan.initial_plate_disp[i]);
    body.setJointVel(2 + i, 0.0);
  }
  world.addMultiBody(&body);

  btBoxShape base_shape(0.5 * base_full);
  base_shape.initializePolyhedralFeatures();
  btMultiBodyLinkCollider base_collider(&body, 1);
  base_collider.setCollisionShape(&base_shape);
  base_collider.setFriction(plan.static_friction);  // one coefficient: set once
  base_collider.setRestitution(0.0);
  base_collider.setCollisionFlags(base_collider.getCollisionFlags() & ~btCollisionObject::CF_HAS_FRICTION_ANCHOR);
  body.getLink(1).m_collider = &base_collider;
  world.addCollisionObject(&base_collider, btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  body.forwardKinematics(scratch_q, scratch_m);
  body.updateCollisionObjectWorldTransforms(scratch_q, scratch_m);

  // The rods' K and C as plain arrays (both symmetric, so the storage order does not matter).
  std::vector<double> k(plan.stiffness.data(), plan.stiffness.data() + n * n);
  std::vector<double> c(plan.damping.data(), plan.damping.data() + n * n);
  std::vector<double> u(n), v(n);
  const btVector3 carriage_lift = -carriage_mass * world.getGravity();
  BareEnd end;
  for (long s = 0; s <= plan.steps; ++s) {
    if (s == plan.steps) {
      end.sliding = body.getJointPos(1) - (in.table_pos[s] - in.table_pos[0]);
      end.top_plate = n > 0 ? body.getJointPos(1 + n) : 0.0;
    }
    pose.setOrigin(btVector3(in.table_pos[s + 1], 0.0, table_z));
    table_motion.setWorldTransform(pose);
    body.clearForcesAndTorques();
    for (int i = 0; i < n; ++i) {
      u[i] = body.getJointPos(2 + i);
      v[i] = body.getJointVel(2 + i);
    }
    for (int i = 0; i < n; ++i) {
      double f = 0.0;
      for (int j = 0; j < n; ++j) f -= k[i * n + j] * u[j] + c[i * n + j] * v[j];
      body.addJointTorque(2 + i, f);
    }
    body.addLinkForce(0, carriage_lift);
    world.stepSimulation(h, 0, h);
  }
  world.removeCollisionObject(&base_collider);
  world.removeMultiBody(&body);
  world.removeRigidBody(&table);
  return end;
}

}  // namespace

BareLoop PrepareBulletBareLoop(const Scenario& scenario) {
  const BulletSettings settings = ReadBulletSettings(scenario);
  if (settings.base_rotation_free) throw std::invalid_argument("the bullet bare loop has the rotation-free base only");
  auto input = std::make_shared<BareInput>(MakeBareInput(scenario, settings.step, "engines.bullet.step"));
  return [input, iterations = settings.solver_iterations] { return RunBullet(*input, iterations); };
}

}  // namespace slidelab
