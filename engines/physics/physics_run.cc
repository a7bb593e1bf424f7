#include "engines/physics/physics_run.h"

#include <cmath>
#include <sstream>
#include <utility>

#include "core/base/error.h"
#include "core/model/run_limits.h"
#include "engines/physics/channel_recorder.h"
#include "engines/physics/physics_validity.h"
#include "engines/physics/stick_slip_emulation.h"

namespace slidelab {

namespace {

void CheckState(const WorldState& state, double t) {
  bool finite = std::isfinite(state.base_pos) && std::isfinite(state.base_vel) &&
                std::isfinite(state.interface_force) && std::isfinite(state.normal_force) &&
                state.plate_disp.allFinite() && state.plate_vel.allFinite();
  if (finite && std::abs(state.base_pos) < kPhysicsRunawayDistance) return;
  std::ostringstream message;
  message << (finite ? "runaway" : "non-finite") << " physics engine state at t = " << t
          << " s: base position " << state.base_pos << " m, base velocity " << state.base_vel
          << " m/s, interface force " << state.interface_force << " N, normal force " << state.normal_force << " N";
  for (int i = 0; i < state.plate_disp.size(); ++i) {
    message << ", plate" << i + 1 << " u " << state.plate_disp[i] << " m, u' " << state.plate_vel[i] << " m/s";
  }
  throw RunError(message.str());
}

}  // namespace

PhysicsRunStats RunPhysics(const PhysicsPlan& plan, const TableMotion& table, PhysicsWorld* world, Result* result,
                           RunProgress* progress) {
  const double h = plan.step;
  StickSlipEmulation friction(plan.static_friction, plan.kinetic_friction);
  ChannelRecorder recorder(plan, table, result);
  PhysicsRunStats stats;

  WorldState state = world->Initial();
  StepCommand command;
  double table_now = table.displacement(0.0);
  PhysicsValidity validity(plan, world->velocity_clamp(), table_now, state.base_pos);
  double table_vel_before = (table.displacement(h) - table_now) / h;
  bool sticking = true;
  const int plates = static_cast<int>(plan.plates.size());
  Eigen::VectorXd elastic(plates), viscous(plates);
  command.plate_force.resize(plates);
  // One step past the last row, which needs the step after it for its accelerations and forces.
  for (long k = 0; k <= plan.steps; ++k) {
    const double t_next = static_cast<double>(k + 1) * h;
    const double table_next = table.displacement(t_next);
    command.table_disp_next = table_next;
    command.table_vel = (table_next - table_now) / h;
    command.friction_coefficient = plan.fixed_base ? 0.0 : friction.coefficient();
    if (!plan.plates.empty()) {
      // Into vectors sized once (a step allocates nothing here); the same products as one expression's.
      elastic.noalias() = plan.stiffness * state.plate_disp;
      viscous.noalias() = plan.damping * state.plate_vel;
      command.plate_force = -(elastic + viscous);
    }
    WorldState next = world->Step(command);
    CheckState(next, t_next);
    ++stats.steps;
    recorder.RecordStep(k, state, next, command, table_vel_before, sticking);
    validity.Check(t_next, next, table_next, recorder.EnergyResidual(next), recorder.EnergyScale());

    if (!plan.fixed_base) {
      const double sliding_vel = next.base_vel - command.table_vel;
      if (auto event = friction.Update(t_next, next.interface_force, next.normal_force, sliding_vel)) {
        if (t_next <= plan.end_time + 1e-12) result->events.push_back(*event);
        if (event->kind == EventKind::kSlipStart) ++stats.slip_starts;
      }
      sticking = friction.sticking() && next.in_contact;
    }
    state = std::move(next);
    table_now = table_next;
    table_vel_before = command.table_vel;
    if (progress) progress->At(t_next);
  }
  return stats;
}

nlohmann::ordered_json PhysicsChannelNotes(const PhysicsPlan& plan) {
  nlohmann::ordered_json notes;
  notes["step_s"] = plan.step;
  notes["output_stride_steps"] = plan.output_stride;
  notes["steps"] = plan.steps + 1;
  notes["accelerations"] = "differenced from the engine's velocities over the step that starts at each row's time";
  notes["interface_forces"] = "from the engine's contact impulses divided by the step (fixed base: plus the weld's force)";
  notes["body_forces"] = "K and C of the scenario applied explicitly as slider forces each step";
  notes["sticking"] = "from the static/kinetic state machine and the contact state";
  if (plan.fixed_base) {
    notes["friction_law"] = "none: the base is welded to the table";
  } else {
    notes["friction_law"] =
        plan.static_friction > plan.kinetic_friction
            ? "emulated: mu_s while sticking, mu_k once the friction is saturated and the base moves relative to the "
              "table, mu_s again when the sliding velocity changes sign"
            : "Coulomb with one coefficient (mu_s = mu_k); stick and slip tracked by the same state machine";
  }
  notes["energy"] = "each term integrated step by step from the engine's forces and velocities (native definitions)";
  return notes;
}

}  // namespace slidelab
