#include "engines/physics/physics_engine.h"

#include <iostream>
#include <sstream>

#include "core/model/table_motion.h"
#include "engines/physics/physics_capabilities.h"
#include "engines/physics/physics_run.h"
#include "engines/physics/physics_validity.h"

namespace slidelab {

std::optional<std::string> PhysicsEngine::CannotRun(const Scenario& scenario) const {
  if (auto reason = PhysicsEngineCannotRun(name(), scenario)) return reason;
  return AdapterCannotRun(scenario);
}

std::optional<SettingProblem> PhysicsEngine::CheckSettings(const Scenario& scenario) const {
  const double step = MakeWorldFactory(scenario)->step();
  if (auto rule = StepDoesNotDivideOutput(scenario, step)) {
    std::ostringstream value;
    value << step;
    return SettingProblem{"engines." + name() + ".step", *rule, value.str()};
  }
  return std::nullopt;
}

Result PhysicsEngine::DoRun(const Scenario& scenario, RunProgress& progress) const {
  const std::unique_ptr<PhysicsWorldFactory> factory = MakeWorldFactory(scenario);
  const std::string step_key = "engines." + name() + ".step";
  const PhysicsPlan plan = BuildPhysicsPlan(scenario, factory->step(), step_key);
  // Before the run, on stderr and in the result, so a run that goes on to fail says why it may have.
  const std::string coarse = CoarseStepWarning(scenario, plan, step_key);
  if (!coarse.empty()) std::cerr << "slidelab: warning: " << name() << ": " << coarse << "\n";
  const TableMotion table = TableMotion::FromExcitation(scenario.excitation);
  const double table_vel_start = (table.displacement(plan.step) - table.displacement(0.0)) / plan.step;
  Result result = MakeResult(name(), scenario);
  PhysicsRunStats stats;
  {
    // The world is gone before AddAfterRun: an engine may report at tear-down.
    const std::unique_ptr<PhysicsWorld> world = factory->MakeWorld(plan, table.displacement(0.0), table_vel_start);
    stats = RunPhysics(plan, table, world.get(), &result, &progress);
  }
  nlohmann::ordered_json info = factory->Describe(plan);
  info["channels"] = PhysicsChannelNotes(plan);
  info["slip_starts"] = stats.slip_starts;
  factory->AddAfterRun(&info);
  if (!coarse.empty()) info["warnings"].push_back(coarse);
  result.engine_info = info;
  return result;
}

}  // namespace slidelab
