#pragma once
// ODE's process-wide state, wrapped once: dInitODE2 on first use, and ODE's error, debug and message
// handlers routed into slidelab. An ODE error or debug message (after which ODE would exit) becomes a
// RunError; an ODE warning (e.g. "LCP internal error") is collected for the run's engine_info.

#include <string>
#include <vector>

namespace slidelab {

// Initialises ODE once per process (thread safe) and its data for the calling thread.
void EnsureOdeInitialised();

// The warnings ODE reported on this thread since the last call, which clears them.
std::vector<std::string> TakeOdeWarnings();

}  // namespace slidelab
