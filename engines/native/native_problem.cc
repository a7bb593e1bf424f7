#include "engines/native/native_problem.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/base/error.h"
#include "core/model/body_model.h"
#include "engines/native/slammer_flexible_result.h"

namespace slidelab {

SlidingProblem NativeProblem(const Scenario& scenario) {
  SlidingProblem problem;
  problem.body = BuildBodyModel(scenario.body);
  problem.gravity_along = scenario.gravity_along_plane();
  problem.normal_force = scenario.normal_force();
  problem.friction = scenario.interface.friction;
  problem.fixed_base = scenario.interface.condition == InterfaceCondition::kFixed;
  problem.downslope_only = scenario.interface.sliding == SlidingDirection::kDownslopeOnly;
  return problem;
}

SlidingProblem RigidProblem(const Scenario& scenario) {
  SlidingProblem problem = NativeProblem(scenario);
  problem.body = RigidBodyModel(scenario.total_mass());
  return problem;
}

std::optional<std::string> FlexibleFormulationCannotRun(const std::string& engine, const Scenario& scenario) {
  if (scenario.simulation.scheme == IntegrationScheme::kSlammer) return SlammerFlexibleCannotRun(engine, scenario);
  return std::nullopt;
}

SolverSettings NativeSettings(const Scenario& scenario, const BodyModel& body) {
  SolverSettings settings;
  settings.output_dt = scenario.simulation.output_dt;
  settings.tolerance = scenario.simulation.tolerance;
  settings.end_time = scenario.excitation.end_time();
  settings.max_step = AutomaticMaxStep(body, scenario.excitation);
  settings.channels_only = scenario.simulation.channels_only;
  // The work, bounded before the run (run_limits.h): the solver's step is the output step cut into
  // whole substeps no longer than max_step.
  const double substeps = std::max(1.0, std::ceil(settings.output_dt / settings.max_step - 1e-9));
  const double steps = settings.end_time / (settings.output_dt / substeps);
  if (!(steps <= scenario.limits.max_steps)) {
    throw InputError(fmt::format(
        "{}: the native solver's step of {:.3g} s (at most a tenth of the body's shortest natural period, a "
        "fiftieth of a sine's period, a record's sample step and simulation.output_dt) gives {:.3g} steps over the {:g} s "
        "of motion and tail; at most {:g} (limits.max_steps raises it)",
        scenario.source_file.empty() ? scenario.name : scenario.source_file, settings.output_dt / substeps, steps,
        settings.end_time, scenario.limits.max_steps));
  }
  return settings;
}

nlohmann::ordered_json NativeInfo(const std::string& formulation, const SolverSettings& settings, const SolverStats& stats) {
  nlohmann::ordered_json info;
  info["formulation"] = formulation;
  info["scheme"] = "exact";
  info["method"] = "stick and Coulomb-slip phases in closed form (complex modal propagation), switches located "
                   "on the exact solution; velocity-dependent slip by Dormand-Prince 5(4)";
  info["output_dt_s"] = settings.output_dt;
  info["internal_step_s"] = stats.internal_step;
  info["event_time_tolerance_s"] = settings.event_time_tolerance;
  info["rk_tolerance"] = settings.tolerance;
  info["steps"] = stats.steps;
  info["peak_turns"] = stats.peak_turns;
  info["peaks"] = "extrema located on the exact solution between rows (docs/outputs.md: peaks)";
  info["accelerations"] = "exact, from the equations of motion";
  return info;
}

void ExpandRigidPlates(const Result& rigid, Result* target) {
  const ChannelLayout from(0);
  const int plates = static_cast<int>(target->channels.size()) == ChannelLayout(0).count
                         ? 0
                         : (static_cast<int>(target->channels.size()) - ChannelLayout(0).count) / 2;
  const ChannelLayout to(plates);
  target->columns.assign(to.count, {});
  auto copy = [&](int source, int destination) { target->columns[destination] = rigid.columns[source]; };
  for (int c = 0; c <= from.base_acc; ++c) copy(c, c);
  for (int i = 0; i < plates; ++i) {
    copy(from.base_acc, to.plate_acc(i));  // a rigid body: every plate moves with the base
    target->columns[to.plate_disp(i)].assign(rigid.rows(), 0.0);
  }
  const int tail = from.count - from.friction_force;
  for (int c = 0; c < tail; ++c) copy(from.friction_force + c, to.friction_force + c);
  target->events = rigid.events;
  // The values located between rows move with their channels, the base's to every plate too.
  target->peaks_method = rigid.peaks_method;
  target->between_rows.clear();
  if (rigid.between_rows.empty()) return;
  target->between_rows.assign(to.count, {});
  for (int c = 0; c <= from.base_acc; ++c) target->between_rows[c] = rigid.between_rows[c];
  for (int i = 0; i < plates; ++i) target->between_rows[to.plate_acc(i)] = rigid.between_rows[from.base_acc];
  for (int c = 0; c < tail; ++c) target->between_rows[to.friction_force + c] = rigid.between_rows[from.friction_force + c];
}

}  // namespace slidelab
