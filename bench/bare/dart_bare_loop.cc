// DART's bare loop: the adapter's skeletons (engines/dart/dart_world.cc: the table on a prismatic joint
// with the VELOCITY actuator, the base on a translational joint, the plates on prismatic joints from
// the base, one box-box contact point through DART's boxed LCP with the contact's process-wide CFM, ERP
// and penetration allowance) built and stepped with DART's calls only.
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

#include <memory>
#include <string>
#include <vector>

#include "bare_loop.h"
#include "engines/dart/dart_settings.h"

namespace slidelab {

namespace {

namespace dd = dart::dynamics;
namespace dc = dart::constraint;

dd::Inertia BoxInertia(double mass, const Eigen::Vector3d& size) {
  dd::Inertia inertia;
  inertia.setMass(mass);
  inertia.setMoment(dd::BoxShape::computeInertia(size, mass));
  return inertia;
}

dd::Inertia CylinderInertia(double mass, double radius, double height) {
  dd::Inertia inertia;
  inertia.setMass(mass);
  inertia.setMoment(dd::CylinderShape::computeInertia(radius, height, mass));
  return inertia;
}

BareEnd RunDart(const BareInput& in, const DartSettings& settings) {
  const PhysicsPlan& plan = in.plan;
  const int n = static_cast<int>(plan.plates.size());
  const double h = plan.step;
  dc::ContactConstraint::setConstraintForceMixing(settings.cfm);
  dc::ContactConstraint::setErrorReductionParameter(settings.erp);
  dc::ContactConstraint::setErrorAllowance(settings.penetration_allowance);

  auto world = dart::simulation::World::create("bare");
  world->setTimeStep(h);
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
  auto solver = std::make_unique<dc::BoxedLcpConstraintSolver>(lcp, nullptr);
  if (settings.collision == "fcl") solver->setCollisionDetector(dart::collision::FCLCollisionDetector::create());
  else solver->setCollisionDetector(dart::collision::DARTCollisionDetector::create());
  solver->getCollisionOption().maxNumContacts = 1;
  world->setConstraintSolver(std::move(solver));

  const Eigen::Vector3d table_size(plan.table_size[0], plan.table_size[1], plan.table_size[2]);
  const Eigen::Vector3d base_size(plan.base_size[0], plan.base_size[1], plan.base_size[2]);
  const double mu = plan.static_friction;  // mu_s = mu_k: the emulation's one coefficient
  const double x0 = in.table_pos[0], v0 = (in.table_pos[1] - in.table_pos[0]) / h;

  auto table = dd::Skeleton::create("table");
  dd::PrismaticJoint::Properties table_props;
  table_props.mName = "table_x";  // the adapter's names: DART renames (and prints) duplicates
  table_props.mAxis = Eigen::Vector3d::UnitX();
  auto table_pair =
      table->createJointAndBodyNodePair<dd::PrismaticJoint>(nullptr, table_props, dd::BodyNode::AspectProperties("table"));
  dd::PrismaticJoint* table_joint = table_pair.first;
  table_pair.second->setInertia(BoxInertia(plan.total_mass, table_size));
  table_joint->setActuatorType(dd::Joint::VELOCITY);
  dd::ShapeNode* table_shape = table_pair.second->createShapeNodeWith<dd::CollisionAspect, dd::DynamicsAspect>(
      std::make_shared<dd::BoxShape>(table_size));
  table_shape->setRelativeTranslation(Eigen::Vector3d(0.0, 0.0, -0.5 * table_size[2]));
  table_shape->getDynamicsAspect()->setRestitutionCoeff(0.0);
  table_shape->getDynamicsAspect()->setFrictionCoeff(mu);
  table_joint->setPosition(0, x0);
  table_joint->setVelocity(0, v0);

  auto body = dd::Skeleton::create("body");
  dd::TranslationalJoint::Properties base_props;
  base_props.mName = "base";
  auto base_pair = body->createJointAndBodyNodePair<dd::TranslationalJoint>(nullptr, base_props,
                                                                             dd::BodyNode::AspectProperties("base"));
  dd::TranslationalJoint* base_joint = base_pair.first;
  dd::BodyNode* base_node = base_pair.second;
  base_node->setInertia(BoxInertia(plan.base_mass, base_size));
  const double base_half = 0.5 * base_size[2];
  dd::ShapeNode* base_shape = base_node->createShapeNodeWith<dd::CollisionAspect, dd::DynamicsAspect>(
      std::make_shared<dd::BoxShape>(base_size));
  base_shape->getDynamicsAspect()->setRestitutionCoeff(0.0);
  base_shape->getDynamicsAspect()->setFrictionCoeff(mu);
  std::vector<dd::PrismaticJoint*> plates;
  for (int i = 0; i < n; ++i) {
    const PlanPlate& p = plan.plates[i];
    dd::PrismaticJoint::Properties props;
    props.mName = "plate" + std::to_string(i + 1) + "_x";
    props.mAxis = Eigen::Vector3d::UnitX();
    props.mT_ParentBodyToJoint.translation() = Eigen::Vector3d(0.0, 0.0, base_half + p.height);
    auto pair = body->createJointAndBodyNodePair<dd::PrismaticJoint>(
        base_node, props, dd::BodyNode::AspectProperties("plate" + std::to_string(i + 1)));
    pair.second->setInertia(CylinderInertia(p.mass, p.radius, p.thickness));
    pair.first->setPosition(0, plan.initial_plate_disp[i]);
    plates.push_back(pair.first);
  }
  // The base this deep in the table (half the allowance, as the adapter), moving with it.
  base_joint->setPositions(Eigen::Vector3d(x0, 0.0, base_half - 0.5 * settings.penetration_allowance));
  base_joint->setVelocities(Eigen::Vector3d(v0, 0.0, 0.0));
  world->addSkeleton(table);
  world->addSkeleton(body);

  std::vector<double> k(plan.stiffness.data(), plan.stiffness.data() + n * n);  // symmetric
  std::vector<double> c(plan.damping.data(), plan.damping.data() + n * n);      // symmetric
  std::vector<double> u(n), v(n);
  BareEnd end;
  for (long s = 0; s <= plan.steps; ++s) {
    if (s == plan.steps) {
      end.sliding = (base_joint->getPosition(0) - x0) - (in.table_pos[s] - x0);
      end.top_plate = n > 0 ? plates[n - 1]->getPosition(0) : 0.0;
    }
    const double table_vel = (in.table_pos[s + 1] - in.table_pos[s]) / h;
    table_joint->setPosition(0, in.table_pos[s]);
    table_joint->setVelocity(0, table_vel);
    table_joint->setCommand(0, table_vel);
    for (int i = 0; i < n; ++i) {
      u[i] = plates[i]->getPosition(0);
      v[i] = plates[i]->getVelocity(0);
    }
    for (int i = 0; i < n; ++i) {
      double f = 0.0;
      for (int j = 0; j < n; ++j) f -= k[i * n + j] * u[j] + c[i * n + j] * v[j];
      plates[i]->setForce(0, f);
    }
    world->step();  // clears the commands and forces
    table_joint->setPosition(0, in.table_pos[s + 1]);
  }
  return end;
}

}  // namespace

BareLoop PrepareDartBareLoop(const Scenario& scenario) {
  const DartSettings settings = ReadDartSettings(scenario);
  auto input = std::make_shared<BareInput>(MakeBareInput(scenario, settings.step, "engines.dart.step"));
  return [input, settings] { return RunDart(*input, settings); };
}

}  // namespace slidelab
