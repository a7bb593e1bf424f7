#include "engines/dart/dart_world.h"

#include <dart/collision/dart/DARTCollisionDetector.hpp>
#include <dart/collision/fcl/FCLCollisionDetector.hpp>
#include <dart/constraint/BoxedLcpConstraintSolver.hpp>
#include <dart/constraint/ContactConstraint.hpp>
#include <dart/constraint/DantzigBoxedLcpSolver.hpp>
#include <dart/constraint/PgsBoxedLcpSolver.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/BoxShape.hpp>
#include <dart/dynamics/CylinderShape.hpp>
#include <dart/dynamics/PrismaticJoint.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/dynamics/TranslationalJoint.hpp>
#include <dart/simulation/World.hpp>

#include <mutex>
#include <sstream>
#include <vector>

#include "core/base/error.h"

namespace slidelab {

namespace {

namespace dd = dart::dynamics;
namespace dc = dart::constraint;

// DART keeps the contact's CFM, ERP and penetration allowance in static members of ContactConstraint:
// one value per process. Worlds alive at the same time (batch threads) must agree on them; a world
// with other values while one is alive is refused rather than silently given the other's.
struct ContactParameters {
  double cfm = 0.0, erp = 0.0, allowance = 0.0;
  bool operator==(const ContactParameters& o) const {
    return cfm == o.cfm && erp == o.erp && allowance == o.allowance;
  }
};

std::mutex parameters_mutex;
int live_worlds = 0;
ContactParameters live_parameters;

void AcquireContactParameters(const ContactParameters& wanted) {
  std::lock_guard<std::mutex> lock(parameters_mutex);
  if (live_worlds > 0 && !(live_parameters == wanted)) {
    std::ostringstream message;
    message << "DART keeps its contact parameters (engines.dart.cfm, erp, penetration_allowance) per process, and "
               "another dart run in this process uses cfm "
            << live_parameters.cfm << ", erp " << live_parameters.erp << ", penetration_allowance "
            << live_parameters.allowance << "; run dart with different contact settings in separate processes";
    throw RunError(message.str());
  }
  ++live_worlds;
  live_parameters = wanted;
  dc::ContactConstraint::setConstraintForceMixing(wanted.cfm);
  dc::ContactConstraint::setErrorReductionParameter(wanted.erp);
  dc::ContactConstraint::setErrorAllowance(wanted.allowance);
}

void ReleaseContactParameters() {
  std::lock_guard<std::mutex> lock(parameters_mutex);
  --live_worlds;
}

// The base starts this far into the table (m), within the penetration allowance, so the contact
// exists from the first step and is never pushed out to zero depth.
double RestDepth(const DartSettings& settings) { return 0.5 * settings.penetration_allowance; }

// The fixed condition's weld: the contact's friction coefficient, so large that the base never slips
// (it would need 1000 times its weight along the plane). A WeldJointConstraint cannot be used: its
// three rotational rows act on neither the rotation-free base nor the velocity-driven table, and
// Dantzig's LCP returns NaN for them.
constexpr double kWeldFriction = 1e3;

// A solid box's or cylinder's inertia about its centre, for DART's BodyNode (rotation never happens:
// the joints are translations only, but DART wants a valid inertia).
dd::Inertia BoxInertia(double mass, const Eigen::Vector3d& size) {
  dd::Inertia inertia;
  inertia.setMass(mass);
  inertia.setMoment(dd::BoxShape::computeInertia(size, mass));
  return inertia;
}

}  // namespace

struct DartWorld::Impl {
  PhysicsPlan plan;
  DartSettings settings;
  int plates = 0;
  dart::simulation::WorldPtr world;
  dd::SkeletonPtr table, body;
  dd::PrismaticJoint* table_joint = nullptr;
  dd::TranslationalJoint* base_joint = nullptr;  // x, y, z of the base, absolute
  dd::BodyNode* table_node = nullptr;
  dd::BodyNode* base_node = nullptr;
  dd::ShapeNode* table_shape = nullptr;
  dd::ShapeNode* base_shape = nullptr;
  std::vector<dd::PrismaticJoint*> plate_joints;
  double table_pos = 0.0;  // m, the table's prescribed position now

  Impl(const PhysicsPlan& p, const DartSettings& s, double table_start, double table_vel_start);
  ~Impl() { ReleaseContactParameters(); }
  void Translate(double table_start, double table_vel_start);
  WorldState Read() const;
};

DartWorld::Impl::Impl(const PhysicsPlan& p, const DartSettings& s, double table_start, double table_vel_start)
    : plan(p), settings(s), plates(static_cast<int>(p.plates.size())) {
  AcquireContactParameters({settings.cfm, settings.erp, settings.penetration_allowance});
  try {
    Translate(table_start, table_vel_start);
  } catch (...) {
    ReleaseContactParameters();
    throw;
  }
}

// The one place where the plan becomes DART's skeletons, shapes, constraints and solver. DART boxes
// take full sizes; a joint's position is its child's offset from the joint's frame in the parent.
//
// - table: its own skeleton, one prismatic joint along x from the world with the VELOCITY actuator:
//   DART sets the joint's velocity to the command each step and gives the body no reaction (it is not
//   "reactive" in the contact), so the contact drags the base with the table's prescribed velocity;
// - base: the body's skeleton, whose root is a translational joint (x, y, z from the world, no
//   rotation: the native model's rotation-free base), so its x coordinate is the base's absolute
//   position and the constraint forces on its x and z coordinates are the friction and the normal force;
// - plates: prismatic joints along x from the base, K and C applied as the joints' forces (which act
//   on the base with the opposite sign);
// - contact: box-box, one point (the base only translates, so where the face's points are does not
//   matter and four points would be redundant LCP rows), friction coefficient the emulation's on both
//   shapes (DART combines the two shapes' coefficients; equal ones combine to themselves);
// - fixed condition: the same contact with friction coefficient kWeldFriction (never slips).
void DartWorld::Impl::Translate(double table_start, double table_vel_start) {
  world = dart::simulation::World::create("slidelab");
  world->setTimeStep(plan.step);
  world->setGravity(Eigen::Vector3d(plan.gravity[0], plan.gravity[1], plan.gravity[2]));
  dc::BoxedLcpSolverPtr lcp;
  if (settings.lcp_solver == "pgs") {
    auto pgs = std::make_shared<dc::PgsBoxedLcpSolver>();
    dc::PgsBoxedLcpSolver::Option option = pgs->getOption();
    option.mMaxIteration = settings.pgs_iterations;
    pgs->setOption(option);
    lcp = pgs;
  } else {
    lcp = std::make_shared<dc::DantzigBoxedLcpSolver>();
  }
  // No secondary solver: DART's default falls back to PGS when Dantzig fails, which would change the
  // method silently.
  auto solver = std::make_unique<dc::BoxedLcpConstraintSolver>(lcp, nullptr);
  if (settings.collision == "fcl") {
    solver->setCollisionDetector(dart::collision::FCLCollisionDetector::create());
  } else {
    solver->setCollisionDetector(dart::collision::DARTCollisionDetector::create());
  }
  solver->getCollisionOption().maxNumContacts = 1;
  world->setConstraintSolver(std::move(solver));

  const Eigen::Vector3d table_size(plan.table_size[0], plan.table_size[1], plan.table_size[2]);
  const Eigen::Vector3d base_size(plan.base_size[0], plan.base_size[1], plan.base_size[2]);

  // Table: its top face the plane z = 0.
  table = dd::Skeleton::create("table");
  dd::PrismaticJoint::Properties table_props;
  table_props.mName = "table_x";
  table_props.mAxis = Eigen::Vector3d::UnitX();
  auto table_pair = table->createJointAndBodyNodePair<dd::PrismaticJoint>(
      nullptr, table_props, dd::BodyNode::AspectProperties("table"));
  table_joint = table_pair.first;
  table_node = table_pair.second;
  table_node->setInertia(BoxInertia(plan.total_mass, table_size));
  table_joint->setActuatorType(dd::Joint::VELOCITY);
  table_shape = table_node->createShapeNodeWith<dd::CollisionAspect, dd::DynamicsAspect>(
      std::make_shared<dd::BoxShape>(table_size));
  table_shape->setRelativeTranslation(Eigen::Vector3d(0.0, 0.0, -0.5 * table_size[2]));
  table_shape->getDynamicsAspect()->setRestitutionCoeff(0.0);
  table_pos = table_start;
  table_joint->setPosition(0, table_start);
  table_joint->setVelocity(0, table_vel_start);

  // Base and plates: the body's skeleton.
  body = dd::Skeleton::create("body");
  dd::TranslationalJoint::Properties base_props;
  base_props.mName = "base";
  auto base_pair = body->createJointAndBodyNodePair<dd::TranslationalJoint>(
      nullptr, base_props, dd::BodyNode::AspectProperties("base"));
  base_joint = base_pair.first;
  base_node = base_pair.second;
  base_node->setInertia(BoxInertia(plan.base_mass, base_size));
  const double base_half = 0.5 * base_size[2];
  base_shape = base_node->createShapeNodeWith<dd::CollisionAspect, dd::DynamicsAspect>(
      std::make_shared<dd::BoxShape>(base_size));
  base_shape->getDynamicsAspect()->setRestitutionCoeff(0.0);
  for (int i = 0; i < plates; ++i) {
    const PlanPlate& plate = plan.plates[i];
    dd::PrismaticJoint::Properties props;
    props.mName = "plate" + std::to_string(i + 1) + "_x";
    props.mAxis = Eigen::Vector3d::UnitX();
    props.mT_ParentBodyToJoint.translation() = Eigen::Vector3d(0.0, 0.0, base_half + plate.height);
    auto pair = body->createJointAndBodyNodePair<dd::PrismaticJoint>(
        base_node, props, dd::BodyNode::AspectProperties("plate" + std::to_string(i + 1)));
    dd::Inertia inertia;
    inertia.setMass(plate.mass);
    inertia.setMoment(dd::CylinderShape::computeInertia(plate.radius, plate.thickness, plate.mass));
    pair.second->setInertia(inertia);
    pair.first->setPosition(0, plan.initial_plate_disp[i]);
    plate_joints.push_back(pair.first);
  }
  base_joint->setPositions(Eigen::Vector3d(table_start, 0.0, base_half - RestDepth(settings)));
  base_joint->setVelocities(Eigen::Vector3d(table_vel_start, 0.0, 0.0));

  world->addSkeleton(table);
  world->addSkeleton(body);
}

WorldState DartWorld::Impl::Read() const {
  WorldState state;
  state.base_pos = base_joint->getPosition(0);
  state.base_vel = base_joint->getVelocity(0);
  state.plate_disp.resize(plates);
  state.plate_vel.resize(plates);
  for (int i = 0; i < plates; ++i) {
    state.plate_disp[i] = plate_joints[i]->getPosition(0);
    state.plate_vel[i] = plate_joints[i]->getVelocity(0);
  }
  return state;
}

DartWorld::DartWorld(const PhysicsPlan& plan, const DartSettings& settings, double table_start,
                     double table_vel_start)
    : impl_(std::make_unique<Impl>(plan, settings, table_start, table_vel_start)) {}

DartWorld::~DartWorld() = default;

WorldState DartWorld::Initial() const { return impl_->Read(); }

WorldState DartWorld::Step(const StepCommand& command) {
  Impl& m = *impl_;
  // The table at its position now, driven at the velocity that carries it to the next step's position.
  m.table_joint->setPosition(0, m.table_pos);
  m.table_joint->setVelocity(0, command.table_vel);
  m.table_joint->setCommand(0, command.table_vel);
  for (int i = 0; i < m.plates; ++i) m.plate_joints[i]->setForce(0, command.plate_force[i]);
  const double mu = m.plan.fixed_base ? kWeldFriction : command.friction_coefficient;
  m.base_shape->getDynamicsAspect()->setFrictionCoeff(mu);
  m.table_shape->getDynamicsAspect()->setFrictionCoeff(mu);
  m.world->step();
  // Land the table exactly on the prescribed position (its integration adds rounding only).
  m.table_pos = command.table_disp_next;
  m.table_joint->setPosition(0, m.table_pos);

  WorldState state = m.Read();
  // The constraint impulses of this step on the base's coordinates, over the step: the contact's (or
  // the weld's) force on the base along x and normal to the plane.
  const Eigen::VectorXd& constraint = m.body->getConstraintForces();
  state.interface_force = constraint[0];
  state.normal_force = constraint[2];
  state.in_contact = m.world->getLastCollisionResult().getNumContacts() > 0 && constraint[2] > 0.0;
  return state;
}

}  // namespace slidelab
