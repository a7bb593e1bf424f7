// The list of verbs, registered in one place for the program and the Python module.
#include "cli/common/commands.h"

namespace slidelab::cli {

void AddAllCommands(CLI::App& app, Action* action) {
  AddRunCommand(app, action);
  AddCheckCommand(app, action);
  AddModesCommand(app, action);
  AddEnginesCommand(app, action);
  AddCompareCommand(app, action);
  AddValidateCommand(app, action);
  AddSynthLabCommand(app, action);
  AddBatchCommand(app, action);
  AddRenderCommand(app, action);
}

}  // namespace slidelab::cli
