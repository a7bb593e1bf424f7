// coupled: the base and the flexible body solved together (the study's formulation, docs/physics.md).
#include "engines/native/native_engines.h"
#include "engines/native/native_problem.h"
#include "engines/native/slammer_flexible_result.h"

namespace slidelab {

namespace {

class CoupledEngine : public Engine {
 public:
  std::string name() const override { return "coupled"; }
  std::string description() const override {
    return "base and flexible body solved together (Botero and Romo's formulation), exact stick/slip phases";
  }
  std::optional<std::string> CannotRun(const Scenario& scenario) const override {
    return FlexibleFormulationCannotRun(name(), scenario);
  }

 protected:
  Result DoRun(const Scenario& scenario, RunProgress& progress) const override {
    if (scenario.simulation.scheme == IntegrationScheme::kSlammer) return SlammerFlexible(name(), scenario);
    const SlidingProblem problem = NativeProblem(scenario);
    SolverSettings settings = NativeSettings(scenario, problem.body);
    settings.progress = &progress;
    const TableMotion table = TableMotion::FromExcitation(scenario.excitation);
    Result result = MakeResult(name(), scenario);
    const SolverStats stats = SolveSliding(problem, table, settings, &result);
    result.engine_info = NativeInfo("coupled", settings, stats);
    return result;
  }
};

}  // namespace

EngineEntry CoupledEngineEntry() {
  EngineEntry entry;
  entry.name = "coupled";
  entry.description = CoupledEngine().description();
  entry.kind = EngineKind::kNative;
  entry.make = [] { return std::make_unique<CoupledEngine>(); };
  return entry;
}

}  // namespace slidelab
