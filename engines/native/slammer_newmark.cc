#include "engines/native/slammer_newmark.h"

#include <cmath>

#include "core/slammer_scheme.h"
#include "core/table_motion.h"
#include "engines/native/native_problem.h"

namespace slidelab {

std::optional<std::string> SlammerSchemeCannotRun(const Scenario& scenario) {
  if (scenario.excitation.kind != ExcitationKind::kRecord) {
    return "simulation.scheme slammer steps at a record's own dt: it needs excitation.kind record";
  }
  if (scenario.interface.friction.law != FrictionLaw::kCoulomb ||
      scenario.interface.friction.kinetic_coefficient != scenario.interface.friction.static_coefficient) {
    return "simulation.scheme slammer has one yield acceleration: it needs Coulomb friction with kinetic = static "
           "(or interface.yield_acceleration_g)";
  }
  return std::nullopt;
}

Result SlammerNewmark(const std::string& engine, const Scenario& scenario) {
  const RecordExcitation& record = scenario.excitation.record;
  const double dt = record.sample_dt;
  const double mass = scenario.total_mass();
  const double gx = scenario.gravity_along_plane();
  const bool fixed = scenario.interface.condition == InterfaceCondition::kFixed;
  const bool two_way = scenario.interface.sliding == SlidingDirection::kTwoWay;
  // SLAMMER's drive is -a_g (its positive values slide the block downslope); it skips exact zeros
  // when its multiplier, -scale here, is positive.
  std::vector<double> drive(record.acceleration.size());
  for (std::size_t i = 0; i < drive.size(); ++i) drive[i] = fixed ? 0.0 : -record.acceleration[i];
  SlammerRigidInput input;
  input.driving_acceleration = drive;
  input.dt = dt;
  input.yield_acceleration = scenario.rigid_yield_acceleration();
  input.two_way = two_way;
  input.gravity_along = gx;
  input.skip_exact_zeros = record.scale < 0.0;
  const SlammerRigidOutput slide = SlammerRigidBlock(input);

  Result rigid = MakeResult(engine, scenario);
  rigid.channels = StandardChannels(0);
  rigid.columns.assign(rigid.channels.size(), {});
  const ChannelLayout c(0);
  const TableMotion table = TableMotion::FromExcitation(scenario.excitation);
  // Rows at every sample, then the tail at the same dt holding SLAMMER's final state (it stops at
  // the record's end).
  const std::size_t samples = slide.sliding.size();
  const auto rows = static_cast<std::size_t>(std::floor(scenario.excitation.end_time() / dt + 1e-9)) + 1;
  rigid.Reserve(rows);
  std::vector<double> row(c.count, 0.0);
  double input_work = 0.0, friction_work = 0.0, kinetic0 = 0.0, previous_power_in = 0.0, previous_power_friction = 0.0;
  int previous_direction = 0;
  for (std::size_t i = 0; i < rows; ++i) {
    const double t = static_cast<double>(i) * dt;
    const std::size_t k = std::min(i, samples - 1);
    const bool in_record = i < samples;
    const double s = slide.sliding[k];
    const double sv = in_record ? slide.sliding_vel[k] : 0.0;
    const double sa = in_record ? slide.sliding_acc[k] : 0.0;
    const double a_g = table.acceleration(t), v_g = table.velocity(t), u_g = table.displacement(t);
    const double friction = mass * (a_g + sa) - mass * gx;  // the base's equation for a rigid block
    const double power_in = friction * v_g, power_friction = -friction * sv;
    if (i > 0) {
      input_work += 0.5 * dt * (power_in + previous_power_in);
      friction_work += 0.5 * dt * (power_friction + previous_power_friction);
    }
    previous_power_in = power_in;
    previous_power_friction = power_friction;
    const double kinetic = 0.5 * mass * (v_g + sv) * (v_g + sv);
    if (i == 0) kinetic0 = kinetic;
    const double gravity = gx * mass * (u_g + s - table.displacement(0.0));
    const int direction = sv > 0 ? 1 : (sv < 0 ? -1 : 0);
    if (direction != previous_direction) {
      if (previous_direction != 0) rigid.events.push_back({t, EventKind::kSlipEnd, previous_direction});
      if (direction != 0) rigid.events.push_back({t, EventKind::kSlipStart, direction});
      previous_direction = direction;
    }
    row[c.time] = t;
    row[c.table_acc] = a_g;
    row[c.table_vel] = v_g;
    row[c.table_disp] = u_g;
    row[c.sliding_disp] = s;
    row[c.sliding_vel] = sv;
    row[c.base_acc] = a_g + sa;
    row[c.friction_force] = friction;
    row[c.normal_force] = scenario.normal_force();
    row[c.base_shear] = 0.0;
    row[c.rod_stress] = 0.0;
    row[c.sticking] = direction == 0 ? 1.0 : 0.0;
    WriteEnergyColumns(c, {input_work, kinetic, kinetic0, 0.0, 0.0, 0.0, friction_work, gravity}, row.data());
    rigid.AppendRow(row.data());
  }
  Result result = MakeResult(engine, scenario);
  ExpandRigidPlates(rigid, &result);
  result.engine_info["formulation"] = "newmark";
  result.engine_info["scheme"] = "slammer";
  result.engine_info["method"] = "SLAMMER's rigorous rigid block (trapezoid rule at the record's dt, its stop rules)";
  result.engine_info["rows"] = "at every record sample; the tail holds SLAMMER's final state (it stops at the record's end)";
  result.engine_info["events"] = "at the sample where the block's velocity leaves or returns to zero (the scheme's resolution)";
  result.engine_info["energy"] = "trapezoid integrals of the sampled forces; the scheme does not balance energy exactly";
  return result;
}

}  // namespace slidelab
