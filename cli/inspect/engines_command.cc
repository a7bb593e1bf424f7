// slidelab engines: what this build can run.
#include <iostream>

#include "cli/common/commands.h"
#include "engines/api/engine_registry.h"

namespace slidelab::cli {

void AddEnginesCommand(CLI::App& app, Action* action) {
  CLI::App* command = app.add_subcommand("engines", "list the engines of this build, compiled in or not");
  command->callback([action] {
    *action = [] {
      auto& registry = EngineRegistry::Global();
      for (const auto& name : registry.names()) {
        // The entry's description: listing the engines opens no engine module.
        if (registry.compiled(name)) std::cout << name << "\t" << registry.Entry(name).description << "\n";
        else std::cout << name << "\tnot compiled in\n";
      }
      return 0;
    };
  });
}

}  // namespace slidelab::cli
