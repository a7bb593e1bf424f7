// Simbody's bare loop: the adapter's tree (engines/simbody/simbody_world.cc: the base on a Slider
// mobilizer along Ground's x, the plates on Sliders along the base's x, the table kinematic) and its
// step: Simbody's M^-1 operator applied to the plates' forces on the tree realized at the start, the
// base-table friction as the one velocity-level Coulomb row (the force that brings the base to the
// table's velocity, clamped to mu N), semi-explicit Euler. Built and stepped with Simbody's calls and
// that arithmetic only. The adapter's realize_each_step path is not reproduced (refused).
#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "bare_loop.h"
#include "engines/simbody/simbody_settings.h"

namespace slidelab {

namespace {

BareEnd RunSimbody(const BareInput& in) {
  using namespace SimTK;
  const PhysicsPlan& plan = in.plan;
  const int n = static_cast<int>(plan.plates.size());
  const double h = plan.step;
  MultibodySystem system;
  SimbodyMatterSubsystem matter(system);
  GeneralForceSubsystem forces(system);
  const auto& bs = plan.base_size;
  const double base_half = 0.5 * bs[2];
  Force::UniformGravity(forces, matter, Vec3(plan.gravity[0], plan.gravity[1], plan.gravity[2]));
  const SimTK::Body::Rigid base_body(
      MassProperties(plan.base_mass, Vec3(0), UnitInertia::brick(0.5 * bs[0], 0.5 * bs[1], base_half)));
  MobilizedBody::Slider base(matter.Ground(), Transform(Vec3(0, 0, base_half)), base_body, Transform());
  std::vector<MobilizedBody::Slider> plates;
  for (int i = 0; i < n; ++i) {
    const PlanPlate& p = plan.plates[i];
    const SimTK::Body::Rigid plate_body(
        MassProperties(p.mass, Vec3(0), UnitInertia::cylinderAlongZ(p.radius, 0.5 * p.thickness)));
    plates.emplace_back(base, Transform(Vec3(0, 0, base_half + p.height)), plate_body, Transform());
  }
  State state = system.realizeTopology();
  system.realizeModel(state);
  const double x0 = in.table_pos[0], v0 = (in.table_pos[1] - in.table_pos[0]) / h;
  base.setQ(state, x0);
  base.setU(state, v0);
  for (int i = 0; i < n; ++i) plates[i].setQ(state, plan.initial_plate_disp[i]);
  // Sliders along one axis: the mass matrix, gravity's accelerations and the normal reaction are those
  // of the tree at its start.
  system.realize(state, Stage::Acceleration);
  const int base_u = base.getFirstUIndex(state), base_q = base.getFirstQIndex(state);
  std::vector<int> plate_u(n), plate_q(n);
  for (int i = 0; i < n; ++i) {
    plate_u[i] = plates[i].getFirstUIndex(state);
    plate_q[i] = plates[i].getFirstQIndex(state);
  }
  const Vector gravity_udot = state.getUDot();
  const double normal = base.findMobilizerReactionOnBodyAtMInGround(state)[1][2];
  Vector unit(state.getNU(), 0.0), base_response;
  unit[base_u] = 1.0;
  matter.multiplyByMInv(state, unit, base_response);
  Vector q = state.getQ(), u = state.getU();
  Vector mobility_forces(state.getNU(), 0.0), applied_udot;

  std::vector<double> k(plan.stiffness.data(), plan.stiffness.data() + n * n);  // symmetric
  std::vector<double> c(plan.damping.data(), plan.damping.data() + n * n);      // symmetric
  const double contact_reach = 0.5 * (plan.table_size[0] + plan.base_size[0]);
  BareEnd end;
  for (long s = 0; s <= plan.steps; ++s) {
    if (s == plan.steps) {
      end.sliding = (q[base_q] - x0) - (in.table_pos[s] - x0);
      end.top_plate = n > 0 ? q[plate_q[n - 1]] : 0.0;
    }
    const double table_vel = (in.table_pos[s + 1] - in.table_pos[s]) / h;
    for (int i = 0; i < n; ++i) {
      double f = 0.0;
      for (int j = 0; j < n; ++j) f -= k[i * n + j] * q[plate_q[j]] + c[i * n + j] * u[plate_u[j]];
      mobility_forces[plate_u[i]] = f;
    }
    matter.multiplyByMInv(state, mobility_forces, applied_udot);
    const double free_acc = gravity_udot[base_u] + applied_udot[base_u];
    const double required = ((table_vel - u[base_u]) / h - free_acc) / base_response[base_u];
    // Past the table's end there is no contact (the table is a box of the plan's size).
    const bool on_table = std::abs(q[base_q] - in.table_pos[s]) < contact_reach;
    const double limit = on_table ? plan.static_friction * std::max(normal, 0.0) : 0.0;
    u += h * (gravity_udot + applied_udot + std::clamp(required, -limit, limit) * base_response);
    q += h * u;  // sliders: qdot = u
  }
  return end;
}

}  // namespace

BareLoop PrepareSimbodyBareLoop(const Scenario& scenario) {
  const SimbodySettings settings = ReadSimbodySettings(scenario);
  if (settings.realize_each_step) throw std::invalid_argument("the simbody bare loop has the M^-1 operator path only");
  auto input = std::make_shared<BareInput>(MakeBareInput(scenario, settings.step, "engines.simbody.step"));
  return [input] { return RunSimbody(*input); };
}

}  // namespace slidelab
