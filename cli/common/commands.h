#pragma once
// The slidelab verbs: each registers its options on the CLI11 app and returns its exit code.

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

#include "core/io/scenario_loader.h"

namespace slidelab::cli {

using Action = std::function<int()>;

// Each adds a subcommand and sets *action to run it when it is the one chosen.
void AddRunCommand(CLI::App& app, Action* action);
void AddCheckCommand(CLI::App& app, Action* action);
void AddModesCommand(CLI::App& app, Action* action);
void AddEnginesCommand(CLI::App& app, Action* action);
void AddCompareCommand(CLI::App& app, Action* action);
void AddValidateCommand(CLI::App& app, Action* action);
void AddSynthLabCommand(CLI::App& app, Action* action);
void AddBatchCommand(CLI::App& app, Action* action);
void AddRenderCommand(CLI::App& app, Action* action);  // a stub when render is not compiled in
// Every verb above, in the order `slidelab --help` lists them: the one list the program and the
// Python module (python/src/verb_binding.cc) both register.
void AddAllCommands(CLI::App& app, Action* action);

// The options every scenario-reading verb shares.
struct ScenarioOptions {
  std::vector<std::string> overrides;  // --set key.path=value
  std::vector<std::string> removals;   // --unset key.path
};
void AddScenarioOptions(CLI::App* command, ScenarioOptions* options);
// The --unset removals and the --set values, for LoadScenario; throws InputError for a malformed one.
std::vector<Override> ScenarioOverrides(const ScenarioOptions& options);

// The flags every verb spells alike (cli/common/verb_flags.cc). --plots / --no-plots on each verb
// that draws plots, `*plots` its default; the old --plot and --no-plot are still accepted, hidden,
// with a one-line note on stderr, until slidelab 0.2.0 (docs/outputs.md: Renamed).
void AddPlotsFlags(CLI::App* command, bool* plots, const std::string& what);
// --no-progress on each verb that shows progress lines on a terminal.
void AddProgressFlag(CLI::App* command, bool* progress);

}  // namespace slidelab::cli
