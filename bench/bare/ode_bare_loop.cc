// ODE's bare loop: the adapter's bodies (engines/ode/ode_world.cc: the kinematic table box, the
// rotation-free base box at its resting depth, plates on sliders, one contact merged from dCollide's
// points, Approx1 friction with the friction rows' own CFM), stepped with ODE's calls only: the contact
// made each step is what every ODE program does (ODE keeps no contacts between steps).
#include <ode/ode.h>

#include <array>
#include <stdexcept>
#include <vector>

#include "bare_loop.h"
#include "engines/ode/ode_settings.h"

namespace slidelab {

namespace {

constexpr double kInertiaScale = 1e6;  // the adapter's rotation-free bodies

void Scale(dMass* mass) {
  for (double& entry : mass->I) entry *= kInertiaScale;
}

BareEnd RunOde(const BareInput& in, const OdeSettings& settings) {
  const PhysicsPlan& plan = in.plan;
  const int n = static_cast<int>(plan.plates.size());
  const double h = plan.step;
  dAllocateODEDataForThread(dAllocateMaskAll);
  dWorldID world = dWorldCreate();
  dWorldSetGravity(world, plan.gravity[0], plan.gravity[1], plan.gravity[2]);
  dWorldSetCFM(world, settings.cfm);
  dWorldSetERP(world, settings.erp);
  dWorldSetQuickStepNumIterations(world, settings.quick_iterations);
  dWorldSetLinearDamping(world, 0.0);
  dWorldSetAngularDamping(world, 0.0);
  dWorldSetAutoDisableFlag(world, 0);
  dSpaceID space = dSimpleSpaceCreate(nullptr);
  dJointGroupID contacts = dJointGroupCreate(0);

  const double x0 = in.table_pos[0], v0 = (in.table_pos[1] - in.table_pos[0]) / h;
  const double table_z = -0.5 * plan.table_size[2];
  dBodyID table = dBodyCreate(world);
  dBodySetKinematic(table);
  dBodySetPosition(table, x0, 0.0, table_z);
  dBodySetLinearVel(table, v0, 0.0, 0.0);
  dGeomID table_geom = dCreateBox(space, plan.table_size[0], plan.table_size[1], plan.table_size[2]);
  dGeomSetBody(table_geom, table);

  const double rest_depth = settings.erp <= 0.0 ? 0.0 : plan.normal_force * h * settings.cfm / settings.erp;
  const double base_half = 0.5 * plan.base_size[2];
  const double base_z = base_half - rest_depth;
  dBodyID base = dBodyCreate(world);
  dMass mass;
  dMassSetBoxTotal(&mass, plan.base_mass, plan.base_size[0], plan.base_size[1], plan.base_size[2]);
  Scale(&mass);
  dBodySetMass(base, &mass);
  dBodySetPosition(base, x0, 0.0, base_z);
  dBodySetLinearVel(base, v0, 0.0, 0.0);
  dBodySetMaxAngularSpeed(base, 0.0);
  dGeomID base_geom = dCreateBox(space, plan.base_size[0], plan.base_size[1], plan.base_size[2]);
  dGeomSetBody(base_geom, base);

  std::vector<dJointID> sliders;
  for (int i = 0; i < n; ++i) {
    const PlanPlate& p = plan.plates[i];
    dBodyID plate = dBodyCreate(world);
    dMass plate_mass;
    dMassSetCylinderTotal(&plate_mass, p.mass, 3, p.radius, p.thickness);
    Scale(&plate_mass);
    dBodySetMass(plate, &plate_mass);
    const double z = base_z + base_half + p.height;
    dBodySetPosition(plate, x0, 0.0, z);
    dBodySetLinearVel(plate, v0, 0.0, 0.0);
    dBodySetMaxAngularSpeed(plate, 0.0);
    dJointID slider = dJointCreateSlider(world, nullptr);
    dJointAttach(slider, plate, base);
    dJointSetSliderAxis(slider, 1.0, 0.0, 0.0);
    dBodySetPosition(plate, x0 + plan.initial_plate_disp[i], 0.0, z);
    sliders.push_back(slider);
  }

  std::vector<double> k(plan.stiffness.data(), plan.stiffness.data() + n * n);  // symmetric
  std::vector<double> c(plan.damping.data(), plan.damping.data() + n * n);      // symmetric
  std::vector<double> u(n), v(n);
  std::array<dContact, 8> contact{};
  BareEnd end;
  for (long s = 0; s <= plan.steps; ++s) {
    if (s == plan.steps) {
      end.sliding = (dBodyGetPosition(base)[0] - x0) - (in.table_pos[s] - x0);
      end.top_plate = n > 0 ? dJointGetSliderPosition(sliders[n - 1]) : 0.0;
    }
    dBodySetPosition(table, in.table_pos[s], 0.0, table_z);
    dBodySetLinearVel(table, (in.table_pos[s + 1] - in.table_pos[s]) / h, 0.0, 0.0);
    for (int i = 0; i < n; ++i) {
      u[i] = dJointGetSliderPosition(sliders[i]);
      v[i] = dJointGetSliderPositionRate(sliders[i]);
    }
    for (int i = 0; i < n; ++i) {
      double f = 0.0;
      for (int j = 0; j < n; ++j) f -= k[i * n + j] * u[j] + c[i * n + j] * v[j];
      dJointAddSliderForce(sliders[i], f);
    }
    const int points = dCollide(base_geom, table_geom, 8, &contact[0].geom, sizeof(dContact));
    if (points > 0) {
      dContactGeom merged = contact[0].geom;
      merged.depth = 0.0;
      for (int a = 0; a < 3; ++a) merged.pos[a] = 0.0;
      for (int p = 0; p < points; ++p) {
        merged.depth += contact[p].geom.depth / points;
        for (int a = 0; a < 3; ++a) merged.pos[a] += contact[p].geom.pos[a] / points;
      }
      contact[0].geom = merged;
      contact[0].surface.mode = dContactApprox1 | dContactSlip1 | dContactSlip2;
      contact[0].surface.mu = plan.static_friction;
      contact[0].surface.slip1 = settings.friction_cfm;
      contact[0].surface.slip2 = settings.friction_cfm;
      contact[0].surface.bounce = 0.0;
      dJointID joint = dJointCreateContact(world, contacts, &contact[0]);
      dJointAttach(joint, dGeomGetBody(merged.g1), dGeomGetBody(merged.g2));
    }
    if (settings.quick_step) dWorldQuickStep(world, h);
    else dWorldStep(world, h);
    dJointGroupEmpty(contacts);
    dBodySetPosition(table, in.table_pos[s + 1], 0.0, table_z);
  }
  dJointGroupDestroy(contacts);
  dSpaceDestroy(space);
  dWorldDestroy(world);
  return end;
}

}  // namespace

BareLoop PrepareOdeBareLoop(const Scenario& scenario) {
  const OdeSettings settings = ReadOdeSettings(scenario);
  if (settings.base_rotation_free) throw std::invalid_argument("the ode bare loop has the rotation-free base only");
  auto input = std::make_shared<BareInput>(MakeBareInput(scenario, settings.step, "engines.ode.step"));
  dInitODE2(0);
  return [input, settings] { return RunOde(*input, settings); };
}

}  // namespace slidelab
