#pragma once
// Every requested engine's settings checked against every scenario before the first engine runs, so
// bad input (engines.bullet.step not dividing simulation.output_dt) stops a command with exit 2
// before any output is written, not after other engines wrote theirs.

#include <string>
#include <vector>

#include "core/model/scenario.h"

namespace slidelab::cli {

// Throws InputError "FILE:LINE: engines.<name>.<key>: RULE (got VALUE)" for the first problem
// (FILE alone when the value came from --set or a default). Engines that are not compiled in or
// cannot run a scenario are passed over: the run reports them (exit 3) and the others still run.
void CheckEngineSettings(const std::vector<const Scenario*>& scenarios, const std::vector<std::string>& engines);

}  // namespace slidelab::cli
