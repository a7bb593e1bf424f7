#include "engines/ode/ode_world.h"

#include <ode/ode.h>

#include <array>
#include <vector>

#include "engines/ode/ode_runtime.h"

#ifndef dDOUBLE
#error "the ode engine needs ODE built in double precision (dDOUBLE)"
#endif

namespace slidelab {

namespace {
// Box-box gives at most 8 points; more are never needed for a face resting on a face.
constexpr int kMaxContacts = 8;
// Rotation-free bodies get their rotational inertia scaled up by this, so that ODE's LCP sees them as
// translating only (their angular speed is also clamped to 0 after each step).
constexpr double kRotationFreeInertiaScale = 1e6;

void ScaleRotationalInertia(dMass* mass) {
  for (double& entry : mass->I) entry *= kRotationFreeInertiaScale;
}
}  // namespace

struct OdeWorld::Impl {
  PhysicsPlan plan;
  OdeSettings settings;
  int plates = 0;
  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contacts = nullptr;
  dBodyID table = nullptr, base = nullptr;
  dGeomID table_geom = nullptr, base_geom = nullptr;
  std::vector<dBodyID> plate_bodies;
  std::vector<dJointID> sliders;
  dJointID weld = nullptr;
  dJointFeedback weld_feedback{};
  std::array<dJointFeedback, kMaxContacts> contact_feedback{};
  // dCollide's points, kept between steps so a step does not clear 2 kB: each step sets every field the
  // contact's mode reads, and the others stay zero.
  std::array<dContact, kMaxContacts> contact{};
  int contact_count = 0;
  double table_z = 0.0;
  bool rotation_free = true;

  Impl(const PhysicsPlan& p, const OdeSettings& s, double table_start, double table_vel_start);
  ~Impl();
  void Translate(double table_start, double table_vel_start);
  void Collide(double friction_coefficient);
  WorldState Read(bool with_forces) const;
};

OdeWorld::Impl::Impl(const PhysicsPlan& p, const OdeSettings& s, double table_start, double table_vel_start)
    : plan(p), settings(s), plates(static_cast<int>(p.plates.size())) {
  EnsureOdeInitialised();
  Translate(table_start, table_vel_start);
}

OdeWorld::Impl::~Impl() {
  if (contacts) dJointGroupDestroy(contacts);
  if (space) dSpaceDestroy(space);  // destroys its geoms
  if (world) dWorldDestroy(world);  // destroys bodies and joints
}

// The one place where the plan becomes ODE's bodies, joints, geoms and world parameters.
void OdeWorld::Impl::Translate(double table_start, double table_vel_start) {
  world = dWorldCreate();
  dWorldSetGravity(world, plan.gravity[0], plan.gravity[1], plan.gravity[2]);
  dWorldSetCFM(world, settings.cfm);
  dWorldSetERP(world, settings.erp);
  dWorldSetQuickStepNumIterations(world, settings.quick_iterations);
  dWorldSetLinearDamping(world, 0.0);
  dWorldSetAngularDamping(world, 0.0);
  dWorldSetAutoDisableFlag(world, 0);
  space = dSimpleSpaceCreate(nullptr);
  contacts = dJointGroupCreate(0);

  // Table: kinematic, its top face the plane z = 0 (ODE boxes take full lengths).
  table = dBodyCreate(world);
  dBodySetKinematic(table);
  table_z = -0.5 * plan.table_size[2];
  dBodySetPosition(table, table_start, 0.0, table_z);
  dBodySetLinearVel(table, table_vel_start, 0.0, 0.0);
  table_geom = dCreateBox(space, plan.table_size[0], plan.table_size[1], plan.table_size[2]);
  dGeomSetBody(table_geom, table);

  rotation_free = !settings.base_rotation_free || plan.fixed_base;
  // ODE's contact is a spring of stiffness ERP / (step CFM): start the base at the depth where it carries
  // the body's weight, so the run does not begin with the base dropping onto the table.
  // A rocking base rests on the four corners of its face, four such springs side by side.
  const double contact_springs = rotation_free ? 1.0 : 4.0;
  const double rest_depth = plan.fixed_base || settings.erp <= 0.0
                                ? 0.0
                                : plan.normal_force * plan.step * settings.cfm / settings.erp / contact_springs;
  const double base_half_height = 0.5 * plan.base_size[2];
  const double base_z = base_half_height - rest_depth;
  base = dBodyCreate(world);
  dMass mass;
  dMassSetBoxTotal(&mass, plan.base_mass, plan.base_size[0], plan.base_size[1], plan.base_size[2]);
  if (rotation_free) ScaleRotationalInertia(&mass);
  dBodySetMass(base, &mass);
  dBodySetPosition(base, table_start, 0.0, base_z);
  dBodySetLinearVel(base, table_vel_start, 0.0, 0.0);
  // Rotation-free: ODE clamps the angular speed to 0 after each step, so the base only translates.
  if (rotation_free) dBodySetMaxAngularSpeed(base, 0.0);
  base_geom = dCreateBox(space, plan.base_size[0], plan.base_size[1], plan.base_size[2]);
  dGeomSetBody(base_geom, base);

  // Plates on sliders along x (body 1 the plate, body 2 the base: position and force are the plate's).
  for (int i = 0; i < plates; ++i) {
    const PlanPlate& plate = plan.plates[i];
    dBodyID body = dBodyCreate(world);
    dMass plate_mass;
    dMassSetCylinderTotal(&plate_mass, plate.mass, 3, plate.radius, plate.thickness);
    if (rotation_free) ScaleRotationalInertia(&plate_mass);
    dBodySetMass(body, &plate_mass);
    dBodySetPosition(body, table_start, 0.0, base_z + base_half_height + plate.height);
    dBodySetLinearVel(body, table_vel_start, 0.0, 0.0);
    if (rotation_free) dBodySetMaxAngularSpeed(body, 0.0);
    dJointID slider = dJointCreateSlider(world, nullptr);
    dJointAttach(slider, body, base);
    dJointSetSliderAxis(slider, 1.0, 0.0, 0.0);
    // The slider's zero is where it was attached; start the plate at its static equilibrium.
    dBodySetPosition(body, table_start + plan.initial_plate_disp[i], 0.0, base_z + base_half_height + plate.height);
    plate_bodies.push_back(body);
    sliders.push_back(slider);
  }

  if (plan.fixed_base) {
    // The weld carries every force between table and base; there is no contact to share it.
    weld = dJointCreateFixed(world, nullptr);
    dJointAttach(weld, base, table);
    dJointSetFixed(weld);
    dJointSetFeedback(weld, &weld_feedback);
  }
}

void OdeWorld::Impl::Collide(double friction_coefficient) {
  contact_count = 0;
  if (plan.fixed_base) return;
  int n = dCollide(base_geom, table_geom, kMaxContacts, &contact[0].geom, sizeof(dContact));
  if (rotation_free && n > 1) {
    // A base that cannot rock needs one contact: the face's points merged at their centroid. Four
    // points on one translating body are redundant rows that make ODE's LCP fail ("LCP internal error")
    // and let single steps slip.
    dContactGeom merged = contact[0].geom;
    merged.depth = 0.0;
    for (int k = 0; k < 3; ++k) merged.pos[k] = 0.0;
    for (int i = 0; i < n; ++i) {
      merged.depth += contact[i].geom.depth / n;
      for (int k = 0; k < 3; ++k) merged.pos[k] += contact[i].geom.pos[k] / n;
    }
    contact[0].geom = merged;
    n = 1;
  }
  for (int i = 0; i < n; ++i) {
    // dContactApprox1: mu is a coefficient of the normal force (without it, a force in newtons).
    contact[i].surface.mode = dContactApprox1 | dContactSlip1 | dContactSlip2;
    contact[i].surface.mu = friction_coefficient;
    // The friction rows' own CFM (ODE's "slip"): with the global CFM a sticking base creeps at
    // CFM x friction force (1e-6 m/s per N), a micrometre over a few seconds.
    contact[i].surface.slip1 = settings.friction_cfm;
    contact[i].surface.slip2 = settings.friction_cfm;
    contact[i].surface.bounce = 0.0;
    dJointID joint = dJointCreateContact(world, contacts, &contact[i]);
    dJointAttach(joint, dGeomGetBody(contact[i].geom.g1), dGeomGetBody(contact[i].geom.g2));
    dJointSetFeedback(joint, &contact_feedback[i]);
  }
  contact_count = n;
}

WorldState OdeWorld::Impl::Read(bool with_forces) const {
  WorldState state;
  state.base_pos = dBodyGetPosition(base)[0];
  state.base_vel = dBodyGetLinearVel(base)[0];
  state.plate_disp.resize(plates);
  state.plate_vel.resize(plates);
  for (int i = 0; i < plates; ++i) {
    state.plate_disp[i] = dJointGetSliderPosition(sliders[i]);
    state.plate_vel[i] = dJointGetSliderPositionRate(sliders[i]);
  }
  if (!with_forces) return state;
  double fx = 0.0, fz = 0.0;
  // Feedback f1 is the force on body 1 of each joint: the base (dCollide's first geom, the weld's first body).
  for (int i = 0; i < contact_count; ++i) {
    fx += contact_feedback[i].f1[0];
    fz += contact_feedback[i].f1[2];
  }
  if (weld) {
    fx += weld_feedback.f1[0];
    fz += weld_feedback.f1[2];
  }
  state.interface_force = fx;
  state.normal_force = fz;
  state.in_contact = plan.fixed_base || contact_count > 0;
  return state;
}

OdeWorld::OdeWorld(const PhysicsPlan& plan, const OdeSettings& settings, double table_start, double table_vel_start)
    : impl_(std::make_unique<Impl>(plan, settings, table_start, table_vel_start)) {}

OdeWorld::~OdeWorld() = default;

WorldState OdeWorld::Initial() const { return impl_->Read(false); }

WorldState OdeWorld::Step(const StepCommand& command) {
  Impl& m = *impl_;
  // The table at its position now, with the velocity that carries it to the next step's position.
  const dReal* now = dBodyGetPosition(m.table);
  dBodySetPosition(m.table, now[0], 0.0, m.table_z);
  dBodySetLinearVel(m.table, command.table_vel, 0.0, 0.0);
  for (int i = 0; i < m.plates; ++i) dJointAddSliderForce(m.sliders[i], command.plate_force[i]);
  m.Collide(command.friction_coefficient);
  if (m.settings.quick_step) dWorldQuickStep(m.world, m.plan.step);
  else dWorldStep(m.world, m.plan.step);
  dJointGroupEmpty(m.contacts);
  // Land the table exactly on the prescribed position (its integration adds rounding only).
  dBodySetPosition(m.table, command.table_disp_next, 0.0, m.table_z);
  return m.Read(true);
}

}  // namespace slidelab
