#include "engines/physics/physics_engine.h"

#include "core/model/table_motion.h"
#include "engines/physics/physics_capabilities.h"
#include "engines/physics/physics_run.h"

namespace slidelab {

std::optional<std::string> PhysicsEngine::CannotRun(const Scenario& scenario) const {
  if (auto reason = PhysicsEngineCannotRun(name(), scenario)) return reason;
  return AdapterCannotRun(scenario);
}

Result PhysicsEngine::DoRun(const Scenario& scenario, RunProgress& progress) const {
  const std::unique_ptr<PhysicsWorldFactory> factory = MakeWorldFactory(scenario);
  const PhysicsPlan plan = BuildPhysicsPlan(scenario, factory->step(), "engines." + name() + ".step");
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
  result.engine_info = info;
  return result;
}

}  // namespace slidelab
