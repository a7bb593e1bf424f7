#pragma once
// The progress line of one engine's run (run, compare, validate, render), drawn by the program's one
// ProgressBar: "botero_romo_free coupled [#####.....] 11500/23000 ms  ...", the simulated time
// reached of the scenario's end time in milliseconds, redrawn five times a second while the engine
// runs and left as one line when it ends. Only on a terminal's stderr and only when `wanted`
// (--no-progress turns it off): redirected, nothing is written.

#include <memory>

#include "core/model/result.h"
#include "core/model/scenario.h"
#include "engines/api/engine.h"

namespace slidelab::cli {

// engine.Run(scenario) with the line; throws what Run throws (the line then ends where the run stopped).
Result RunWithProgress(const Engine& engine, std::shared_ptr<const Scenario> scenario, bool wanted);

}  // namespace slidelab::cli
