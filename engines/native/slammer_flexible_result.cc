#include "engines/native/slammer_flexible_result.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "core/model/body_model.h"
#include "core/slammer/flexible_schemes.h"
#include "core/model/table_motion.h"
#include "engines/native/sampled_rows.h"
#include "engines/native/slammer_newmark.h"

namespace slidelab {

std::optional<std::string> SlammerFlexibleCannotRun(const std::string& formulation, const Scenario& scenario) {
  if (scenario.body.kind != BodyKind::kModal) {
    return "simulation.scheme slammer runs " + formulation +
           " for body.kind modal only (SLAMMER's one-mode sliding mass); use scheme exact for a lumped or rigid body";
  }
  if (auto reason = SlammerSchemeCannotRun(scenario)) return reason;
  if (scenario.interface.sliding != SlidingDirection::kDownslopeOnly) {
    return "SLAMMER's " + formulation + " scheme slides one way: it needs interface.sliding downslope-only";
  }
  return std::nullopt;
}

namespace {

// The mode's constants in SI (Rathje and Bray 2000; body_model.cc's modal body).
struct ModeConstants {
  double total_mass, modal_mass, participation, stiffness, damping;
};

ModeConstants Mode(const Scenario& scenario) {
  const double mass = scenario.total_mass();
  const double omega = 2.0 * std::numbers::pi / ModalBodyProperties(scenario.body).period_s;
  return {mass, mass / 2.0, 2.0 * mass / std::numbers::pi, omega * omega * mass / 2.0,
          2.0 * scenario.body.damping.ratio * omega * mass / 2.0};
}

}  // namespace

SlammerFlexibleInput SlammerFlexibleInputFor(const Scenario& scenario, std::span<const double> table_acceleration,
                                             double dt) {
  const bool fixed = scenario.interface.condition == InterfaceCondition::kFixed;
  SlammerFlexibleInput input;
  input.table_acceleration = table_acceleration;  // a_g, scale applied: SLAMMER's ain * scal * g
  input.dt = dt;
  input.yield_acceleration = fixed ? std::numeric_limits<double>::infinity() : scenario.rigid_yield_acceleration();
  input.period = ModalBodyProperties(scenario.body).period_s;
  input.damping_ratio = scenario.body.damping.ratio;
  return input;
}

SlammerFlexibleSummary SummarizeSlammerFlexible(const std::string& formulation, const Scenario& scenario) {
  const RecordExcitation& record = *scenario.excitation.record();  // SlammerFlexibleCannotRun checked it
  const SlammerFlexibleInput input = SlammerFlexibleInputFor(scenario, record.acceleration, record.sample_dt);
  const SlammerFlexibleOutput out = formulation == "coupled" ? SlammerCoupledScheme(input) : SlammerDecoupledScheme(input);
  SlammerFlexibleSummary summary;
  for (double s : out.sliding) summary.max_abs = std::max(summary.max_abs, std::abs(s));
  summary.permanent = std::abs(out.sliding.back());
  // SlammerFlexible's tail rows rest (s' = 0); without a tail its last row is the last sample's.
  const bool has_tail = SampledRowCount(scenario, record.sample_dt) > out.sliding.size();
  summary.ended_sticking = has_tail || out.sliding_vel.back() == 0.0;
  return summary;
}

Result SlammerFlexible(const std::string& formulation, const Scenario& scenario) {
  const bool coupled = formulation == "coupled";
  const RecordExcitation& record = *scenario.excitation.record();  // SlammerSchemeCannotRun checked it
  const double dt = record.sample_dt;
  const double gx = scenario.gravity_along_plane();
  const ModeConstants mode = Mode(scenario);

  const SlammerFlexibleInput input = SlammerFlexibleInputFor(scenario, record.acceleration, dt);
  const SlammerFlexibleOutput out = coupled ? SlammerCoupledScheme(input) : SlammerDecoupledScheme(input);

  Result result = MakeResult(formulation, scenario);
  const ChannelLayout c(1);
  const TableMotion table = TableMotion::FromExcitation(scenario.excitation);
  // Rows at every sample, then the tail at the same dt holding SLAMMER's final displacements (it
  // stops at the record's end).
  const std::size_t samples = out.sliding.size();
  const std::size_t rows = SampledRowCount(scenario, dt);
  result.Reserve(rows);
  std::vector<double> row(c.count, 0.0);
  const double ratio = mode.participation / mode.total_mass;  // L / M_t
  TrapezoidSum input_work, friction_work, damping_work;
  SampledSlipEvents events;
  double kinetic0 = 0.0, strain0 = 0.0, gravity_origin = 0.0;
  for (std::size_t i = 0; i < rows; ++i) {
    const double t = static_cast<double>(i) * dt;
    const std::size_t k = std::min(i, samples - 1);
    const bool in_record = i < samples;
    SampledSlip sample{t, table.acceleration(t), table.velocity(t), table.displacement(t), out.sliding[k],
                       in_record ? out.sliding_vel[k] : 0.0, in_record ? out.sliding_acc[k] : 0.0};
    const double q = out.modal_disp[k];
    const double qv = in_record ? out.modal_vel[k] : 0.0, qa = in_record ? out.modal_acc[k] : 0.0;
    const double s = sample.sliding_disp, sv = sample.sliding_vel;
    // SLAMMER reports |s| (its store and its result, Coupled.java and Decoupled.java): its coupled
    // s ends below 0 when a slip's first trapezoid step turns back (s' < 0, the stop split skipped
    // at dd = 0), which downslope-only forbids. The sliding columns keep its convention; the
    // energies use s itself.
    sample.sliding_disp = std::abs(s);
    // Total momentum of block and mode: M_t (a_g + s'') + L q'' = F + M_t g_x (for decoupled, the
    // block's M_t (a_eq + s'') with a_eq = a_g + (L / M_t) q'', the same expression).
    sample.friction_force = mode.total_mass * (sample.table_acc + sample.sliding_acc) + mode.participation * qa -
                            mode.total_mass * gx;
    sample.normal_force = scenario.normal_force();
    // Coupled: the whole body in the absolute frame. Decoupled: the block under the equivalent
    // motion, as the exact decoupled engine reports it (strain and damping stay in the body).
    const double v_drive = coupled ? sample.table_vel : sample.table_vel + ratio * qv;
    const double u_drive = coupled ? sample.table_disp : sample.table_disp + ratio * q;
    input_work.Add(sample.friction_force * v_drive, dt);
    friction_work.Add(-sample.friction_force * sv, dt);
    damping_work.Add(coupled ? mode.damping * qv * qv : 0.0, dt);
    const double base_vel = v_drive + sv;
    const double kinetic = coupled ? 0.5 * mode.total_mass * base_vel * base_vel + mode.participation * base_vel * qv +
                                         0.5 * mode.modal_mass * qv * qv
                                   : 0.5 * mode.total_mass * base_vel * base_vel;
    const double strain = coupled ? 0.5 * mode.stiffness * q * q : 0.0;
    const double gravity_position = mode.total_mass * (u_drive + s) + (coupled ? mode.participation * q : 0.0);
    if (i == 0) {
      kinetic0 = kinetic;
      strain0 = strain;
      gravity_origin = gravity_position;
    }
    events.Observe(t, sv, &result.events);
    WriteSampledSlipColumns(c, sample, row.data());
    // The top's absolute acceleration: on the sliding base (coupled), on the fixed base (decoupled).
    row[c.plate_acc(0)] = (coupled ? sample.table_acc + sample.sliding_acc : sample.table_acc) + qa;
    row[c.plate_disp(0)] = q;
    row[c.base_shear] = mode.stiffness * q + mode.damping * qv;
    row[c.rod_stress] = 0.0;
    WriteEnergyColumns(c, {input_work.total(), kinetic, kinetic0, strain, strain0, damping_work.total(),
                           friction_work.total(), gx * (gravity_position - gravity_origin)},
                       row.data());
    result.AppendRow(row.data());
  }
  // SLAMMER's coupled steps keep an undamped alternating mode that each slip start excites; it
  // dominates when the mode has few steps per period (docs/formulations.md). Said, not refused.
  const double steps_per_period = input.period / dt;
  if (coupled && steps_per_period < 10.0) {
    result.engine_info["warnings"] = nlohmann::ordered_json::array(
        {fmt::format("T = {:g} s is only {:.3g} record steps: SLAMMER's coupled scheme may be far from the exact "
                     "solution there (up to 20 % at 2 to 10 steps on the shared records; below one step its stiff "
                     "limit is not the rigid block); compare with scheme exact",
                     input.period, steps_per_period)});
  }
  result.engine_info["formulation"] = formulation;
  result.engine_info["scheme"] = "slammer";
  result.engine_info["method"] =
      coupled ? "SLAMMER's coupled scheme (Coupled.java): the mode by Newmark-beta (average acceleration) at the "
                "record's dt with the sliding mass while sliding, the block by the trapezoid rule, a stop placed where "
                "s' crosses zero; linear elastic, constant ky, one way"
              : "SLAMMER's decoupled scheme (Decoupled.java): the fixed-base mode by Newmark-beta (average acceleration) "
                "at the record's dt, then the block under its equivalent acceleration, exact for it linear over a step, "
                "SLAMMER's start and stop rules; linear elastic, constant ky, one way";
  result.engine_info["damping"] = "body.damping.ratio is SLAMMER's total damping (its soil ratio plus its foundation term)";
  result.engine_info["gravity"] = "enters through ky only: SLAMMER's mode feels no g sin(theta) (its angle is 0)";
  result.engine_info["plates"] = coupled ? "plate1 is the top of the sliding mass (SLAMMER's u), on the sliding base"
                                         : "plate1 is the fixed-base response (SLAMMER's u; the decoupling assumption)";
  NoteSampledRowsAndEvents(&result.engine_info);
  result.engine_info["energy"] = coupled ? "trapezoid integrals of the sampled forces and states of block and mode; the "
                                           "scheme does not balance energy exactly"
                                         : "of the block under the equivalent motion, trapezoid integrals of the sampled "
                                           "forces; strain and damping stay in the fixed-base body; the scheme does not "
                                           "balance energy exactly";
  return result;
}

}  // namespace slidelab
