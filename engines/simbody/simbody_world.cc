#include "engines/simbody/simbody_world.h"

#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/base/error.h"

namespace slidelab {

struct SimbodyWorld::Impl {
  PhysicsPlan plan;
  bool realize_each_step = false;
  int plates = 0;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::Force::DiscreteForces applied{forces, matter};
  SimTK::MobilizedBody::Slider base;
  std::vector<SimTK::MobilizedBody::Slider> plate_bodies;
  // The body's state (q, u, time), and the tree at its start, realized through Acceleration with no
  // applied forces: gravity's accelerations and the normal reaction.
  SimTK::State state, start;
  SimTK::Vector q, u;             // m, m/s
  SimTK::Vector mobility_forces;  // N, generalized forces of the plates' sliders over the step
  SimTK::Vector gravity_udot;     // m/s2, the tree's accelerations under gravity alone
  SimTK::Vector applied_udot;     // m/s2, M^-1 times the plates' forces
  SimTK::Vector base_response;    // M^-1 times a unit force on the base's mobility (1/kg)
  double normal = 0.0;            // N, the base mobilizer's reaction normal to the plane
  double time = 0.0;              // s, for the error message (the State's own time is not advanced:
                                  // updTime would invalidate its cache stages every step)
  // The mobilities' and coordinates' indices, looked up once (Simbody finds them through the State's
  // cache and a dynamic_cast: 6 % of a step when read every step, by perf).
  int base_u = 0, base_q = 0;
  std::vector<int> plate_u, plate_q;

  Impl(const PhysicsPlan& p, const SimbodySettings& settings, double table_start, double table_vel_start);
  void Translate();
  void Accelerations();
  WorldState Read() const;
};

SimbodyWorld::Impl::Impl(const PhysicsPlan& p, const SimbodySettings& settings, double table_start,
                         double table_vel_start)
    : plan(p), realize_each_step(settings.realize_each_step), plates(static_cast<int>(p.plates.size())) {
  Translate();
  state = system.realizeTopology();
  system.realizeModel(state);
  base_u = base.getFirstUIndex(state);
  base_q = base.getFirstQIndex(state);
  for (const auto& plate : plate_bodies) {
    plate_u.push_back(plate.getFirstUIndex(state));
    plate_q.push_back(plate.getFirstQIndex(state));
  }
  // The body at rest on the table (moving with it), the plates in static equilibrium along the plane.
  base.setQ(state, table_start);
  base.setU(state, table_vel_start);
  for (int i = 0; i < plates; ++i) plate_bodies[i].setQ(state, plan.initial_plate_disp[i]);
  mobility_forces.resize(state.getNU());
  mobility_forces = 0;
  start = state;
  system.realize(start, SimTK::Stage::Acceleration);
  gravity_udot = start.getUDot();
  normal = base.findMobilizerReactionOnBodyAtMInGround(start)[1][2];
  SimTK::Vector unit(state.getNU(), 0.0);
  unit[base_u] = 1.0;
  matter.multiplyByMInv(start, unit, base_response);
  q = state.getQ();
  u = state.getU();
}

// The one place where the plan becomes Simbody's tree. A Slider mobilizer translates its body along the
// common x axis of its frames: the base slides on Ground's x (the plane; its coordinate is its absolute
// position along the plane, rotation-free as in the native model, and the mobilizer's reaction normal
// to the plane is the contact's normal force), the plates on the base's x. The table itself is
// kinematic: it enters only through the friction, which drives the base towards the table's velocity.
// Boxes and cylinders take half sizes in Simbody's unit inertias.
void SimbodyWorld::Impl::Translate() {
  using namespace SimTK;
  const auto& bs = plan.base_size;
  const double base_half = 0.5 * bs[2];
  Force::UniformGravity(forces, matter, Vec3(plan.gravity[0], plan.gravity[1], plan.gravity[2]));
  const SimTK::Body::Rigid base_body(
      MassProperties(plan.base_mass, Vec3(0), UnitInertia::brick(0.5 * bs[0], 0.5 * bs[1], base_half)));
  base = MobilizedBody::Slider(matter.Ground(), Transform(Vec3(0, 0, base_half)), base_body, Transform());
  for (int i = 0; i < plates; ++i) {
    const PlanPlate& plate = plan.plates[i];
    const SimTK::Body::Rigid plate_body(
        MassProperties(plate.mass, Vec3(0), UnitInertia::cylinderAlongZ(plate.radius, 0.5 * plate.thickness)));
    plate_bodies.emplace_back(base, Transform(Vec3(0, 0, base_half + plate.height)), plate_body, Transform());
  }
}

// The tree's accelerations under gravity and the plates' forces, without the friction, into
// gravity_udot + applied_udot. Sliders along one axis: the mass matrix, gravity's generalized forces
// and the reaction normal to the plane do not depend on the configuration or the velocities, so by
// default Simbody's M^-1 operator is applied to the plates' forces on the tree realized at the start.
// realize_each_step has Simbody realize the moving state through Acceleration every step instead (its
// general path, which would also hold for a tree whose mass matrix changes); the two agree to rounding
// (tests/engines/simbody/simbody_friction_test.cc).
void SimbodyWorld::Impl::Accelerations() {
  if (!realize_each_step) {
    matter.multiplyByMInv(start, mobility_forces, applied_udot);
    return;
  }
  state.updQ() = q;
  state.updU() = u;
  applied.setAllMobilityForces(state, mobility_forces);
  system.realize(state, SimTK::Stage::Acceleration);
  applied_udot = state.getUDot() - gravity_udot;
  normal = base.findMobilizerReactionOnBodyAtMInGround(state)[1][2];
}

WorldState SimbodyWorld::Impl::Read() const {
  WorldState out;
  out.base_pos = q[base_q];
  out.base_vel = u[base_u];
  out.plate_disp.resize(plates);
  out.plate_vel.resize(plates);
  for (int i = 0; i < plates; ++i) {
    out.plate_disp[i] = q[plate_q[i]];
    out.plate_vel[i] = u[plate_u[i]];
  }
  return out;
}

SimbodyWorld::SimbodyWorld(const PhysicsPlan& plan, const SimbodySettings& settings, double table_start,
                           double table_vel_start) {
  try {
    impl_ = std::make_unique<Impl>(plan, settings, table_start, table_vel_start);
  } catch (const SimTK::Exception::Base& e) {
    throw RunError(std::string("Simbody could not build the model: ") + e.what());
  }
}

SimbodyWorld::~SimbodyWorld() = default;

WorldState SimbodyWorld::Initial() const { return impl_->Read(); }

// One semi-explicit Euler step (velocities, then positions with the new velocities, as Bullet, ODE and
// MuJoCo step). The friction is the base-table velocity constraint of one row with its impulse bounded
// by mu N h: the force that brings the base to the table's velocity at the end of the step (Simbody's
// response of the tree to a force on the base) when it is within mu N, else mu N against it. That is
// the exact solution of the velocity-level Coulomb problem the other engines' contact solvers solve.
WorldState SimbodyWorld::Step(const StepCommand& command) {
  Impl& m = *impl_;
  const double h = m.plan.step;
  try {
    for (int i = 0; i < m.plates; ++i) m.mobility_forces[m.plate_u[i]] = command.plate_force[i];
    m.Accelerations();
    const double free_acc = m.gravity_udot[m.base_u] + m.applied_udot[m.base_u];
    const double required = ((command.table_vel - m.u[m.base_u]) / h - free_acc) / m.base_response[m.base_u];
    // The table is a box of the plan's size: a base past its end has no contact, no normal force and no
    // friction (the mobilizer cannot let it fall; the driver's validity check stops such a run).
    const double table_now = command.table_disp_next - h * command.table_vel;
    const bool on_table = std::abs(m.q[m.base_q] - table_now) < 0.5 * (m.plan.table_size[0] + m.plan.base_size[0]);
    const double normal = on_table ? m.normal : 0.0;
    const double limit = command.friction_coefficient * std::max(normal, 0.0);
    const double friction = m.plan.fixed_base ? required : std::clamp(required, -limit, limit);
    m.u += h * (m.gravity_udot + m.applied_udot + friction * m.base_response);
    m.q += h * m.u;  // sliders: qdot = u
    m.time += h;

    WorldState out = m.Read();
    out.interface_force = friction;
    out.normal_force = normal;
    out.in_contact = on_table && normal > 0.0;
    return out;
  } catch (const SimTK::Exception::Base& e) {
    throw RunError(std::string("Simbody failed at t = ") + std::to_string(m.time) + " s: " + e.what());
  }
}

}  // namespace slidelab
