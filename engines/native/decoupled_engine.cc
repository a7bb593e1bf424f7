// decoupled: the fixed-base response gives the total inertia force; its equivalent acceleration drives
// a rigid block of the total mass (gravity applied once, there). docs/physics.md: formulations.
#include <algorithm>

#include "core/solver/equivalent_motion.h"
#include "engines/native/native_engines.h"
#include "engines/native/native_problem.h"
#include "engines/native/slammer_flexible_result.h"

namespace slidelab {

namespace {

class DecoupledEngine : public Engine {
 public:
  std::string name() const override { return "decoupled"; }
  std::string description() const override {
    return "fixed-base response, then a rigid block driven by its equivalent acceleration";
  }
  std::optional<std::string> CannotRun(const Scenario& scenario) const override {
    return FlexibleFormulationCannotRun(name(), scenario);
  }

 protected:
  Result DoRun(const Scenario& scenario, RunProgress& progress) const override {
    if (scenario.simulation.scheme == IntegrationScheme::kSlammer) return SlammerFlexible(name(), scenario);
    const TableMotion table = TableMotion::FromExcitation(scenario.excitation);
    // 1. The body on a fixed base.
    SlidingProblem fixed = NativeProblem(scenario);
    fixed.fixed_base = true;
    SolverSettings settings = NativeSettings(scenario, fixed.body);
    settings.progress = &progress;
    progress.BeginPass(0, 2);
    Result body_result = MakeResult(name(), scenario);
    const SolverStats body_stats = SolveSliding(fixed, table, settings, &body_result);
    // 2. The rigid block under the equivalent motion.
    SlidingProblem block = RigidProblem(scenario);
    block.fixed_base = scenario.interface.condition == InterfaceCondition::kFixed;
    Result block_result = MakeResult(name(), scenario);
    block_result.channels = StandardChannels(0);
    block_result.columns.assign(block_result.channels.size(), {});
    SolverStats block_stats;
    progress.BeginPass(1, 2);
    if (fixed.body.size() > 0) {
      // The fixed-base propagation is exact over any span inside a table segment, so the states it
      // keeps need not be as dense as the solver's step: one per output row bounds the memory (a
      // stiff body's microsecond step kept 24 million states, 2.4 GB, over a 90 s record).
      const double kept_state_spacing = std::max(body_stats.internal_step, settings.output_dt);
      const EquivalentMotion equivalent(fixed.body, table, fixed.gravity_along, kept_state_spacing);
      block_stats = SolveSliding(block, equivalent, settings, &block_result);
      // The block's "table" channels are the equivalent motion: keep them for base_acc, then
      // report the real table.
      const ChannelLayout b(0);
      auto& base_acc = block_result.columns[b.base_acc];
      for (std::size_t r = 0; r < base_acc.size(); ++r) {
        const double t = block_result.columns[b.time][r];
        base_acc[r] = table.acceleration(t) + (base_acc[r] - equivalent.acceleration(t));
      }
    } else {
      block_stats = SolveSliding(block, table, settings, &block_result);
    }
    // 3. One result: sliding, friction and energies of the block; plates, shear and stress of the
    // fixed-base body (the decoupling assumption: sliding does not feed back into the body).
    Result result = MakeResult(name(), scenario);
    ExpandRigidPlates(block_result, &result);
    const ChannelLayout layout(fixed.body.size());
    for (int c : {layout.table_acc, layout.table_vel, layout.table_disp, layout.base_shear, layout.rod_stress}) {
      result.columns[c] = body_result.columns[c];
    }
    for (int i = 0; i < fixed.body.size(); ++i) {
      result.columns[layout.plate_acc(i)] = body_result.columns[layout.plate_acc(i)];
      result.columns[layout.plate_disp(i)] = body_result.columns[layout.plate_disp(i)];
    }
    // Between rows: sliding from the block, the table, plates and stress from the fixed-base body.
    // The block's base_acc is of the equivalent motion, so the reported one has its rows only.
    if (fixed.body.size() > 0) {
      result.between_rows[layout.base_acc] = {};
      for (int c : {layout.table_acc, layout.rod_stress}) result.between_rows[c] = body_result.between_rows[c];
      for (int i = 0; i < fixed.body.size(); ++i) {
        result.between_rows[layout.plate_acc(i)] = body_result.between_rows[layout.plate_acc(i)];
      }
      result.peaks_method += "; base_acc at output rows";
    }
    result.engine_info = NativeInfo("decoupled", settings, block_stats);
    result.engine_info["plates"] = "fixed-base response (the decoupling assumption)";
    result.engine_info["energy"] = "of the rigid block under the equivalent motion a_eq; strain and damping are in "
                                   "the fixed-base body, not in this balance";
    return result;
  }
};

}  // namespace

EngineEntry DecoupledEngineEntry() {
  EngineEntry entry;
  entry.name = "decoupled";
  entry.description = DecoupledEngine().description();
  entry.kind = EngineKind::kNative;
  entry.make = [] { return std::make_unique<DecoupledEngine>(); };
  return entry;
}

}  // namespace slidelab
