#include "cli/common/engine_settings_check.h"

#include "core/base/error.h"
#include "core/io/yaml_reader.h"
#include "engines/api/engine_registry.h"

namespace slidelab::cli {

void CheckEngineSettings(const std::vector<const Scenario*>& scenarios, const std::vector<std::string>& engines) {
  const EngineRegistry& registry = EngineRegistry::Global();
  for (const Scenario* scenario : scenarios) {
    for (const auto& name : engines) {
      if (!registry.compiled(name)) continue;
      const Engine& engine = registry.Get(name);
      if (engine.CannotRun(*scenario)) continue;
      if (auto problem = engine.CheckSettings(*scenario)) {
        const std::string where = scenario->source_file.empty() ? "<scenario>"
                                                                : LocateKeyInFile(scenario->source_file, problem->key);
        throw InputError(where + ": " + problem->key + ": " + problem->rule + " (got " + problem->value + ")");
      }
    }
  }
}

}  // namespace slidelab::cli
