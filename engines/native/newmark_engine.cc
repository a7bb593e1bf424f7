// newmark: the body taken as one rigid block of its total mass (Newmark 1965).
#include "engines/native/native_engines.h"
#include "engines/native/native_problem.h"
#include "engines/native/slammer_newmark.h"

namespace slidelab {

namespace {

class NewmarkEngine : public Engine {
 public:
  std::string name() const override { return "newmark"; }
  std::string description() const override { return "the body as one rigid block of its total mass (Newmark)"; }
  std::optional<std::string> CannotRun(const Scenario& scenario) const override {
    if (scenario.simulation.scheme == IntegrationScheme::kSlammer) return SlammerSchemeCannotRun(scenario);
    return std::nullopt;
  }

 protected:
  Result DoRun(const Scenario& scenario, RunProgress& progress) const override {
    if (scenario.simulation.scheme == IntegrationScheme::kSlammer) return SlammerNewmark(name(), scenario);
    const SlidingProblem problem = RigidProblem(scenario);
    SolverSettings settings = NativeSettings(scenario, problem.body);
    settings.progress = &progress;
    const TableMotion table = TableMotion::FromExcitation(scenario.excitation);
    Result rigid = MakeResult(name(), scenario);
    rigid.channels = StandardChannels(0);
    rigid.columns.assign(rigid.channels.size(), {});
    const SolverStats stats = SolveSliding(problem, table, settings, &rigid);
    Result result = MakeResult(name(), scenario);
    ExpandRigidPlates(rigid, &result);
    result.engine_info = NativeInfo("newmark", settings, stats);
    result.engine_info["plates"] = "rigid: every plate moves with the base (plateK_disp = 0)";
    return result;
  }
};

}  // namespace

EngineEntry NewmarkEngineEntry() {
  EngineEntry entry;
  entry.name = "newmark";
  entry.description = NewmarkEngine().description();
  entry.kind = EngineKind::kNative;
  entry.make = [] { return std::make_unique<NewmarkEngine>(); };
  return entry;
}

}  // namespace slidelab
