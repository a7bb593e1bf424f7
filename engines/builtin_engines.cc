#include "engines/builtin_engines.h"

#include "core/compare/compare_section.h"
#include "engines/bullet/factory.h"
#include "engines/dart/factory.h"
#include "engines/mujoco/factory.h"
#include "engines/native/native_engines.h"
#include "engines/ode/factory.h"
#include "engines/simbody/factory.h"

namespace slidelab {

// The process-wide registry lives beside the list of built-in engines, so that engines/api stays
// below the engines it registers.
EngineRegistry& EngineRegistry::Global() {
  static EngineRegistry* registry = [] {
    auto* built = new EngineRegistry();
    RegisterBuiltinEngines(built);
    return built;
  }();
  return *registry;
}

// The registry's list: one line per engine.
void RegisterBuiltinEngines(EngineRegistry* registry) {
  for (auto& entry : NativeEngineEntries()) registry->Add(std::move(entry));
  registry->Add(BulletEngineEntry());
  registry->Add(OdeEngineEntry());
  registry->Add(MujocoEngineEntry());
  registry->Add(DartEngineEntry());
  registry->Add(SimbodyEngineEntry());
}

const ScenarioSections& BuiltinScenarioSections() {
  static const ScenarioSections sections = [] {
    ScenarioSections built;
    built.Register(CompareSectionSpec());  // read by run, check and compare alike
    const EngineRegistry& registry = EngineRegistry::Global();
    for (const auto& name : registry.names()) {
      for (const auto& section : registry.Entry(name).sections) built.Register(section);
    }
    return built;
  }();
  return sections;
}

}  // namespace slidelab
