#pragma once
// MuJoCo's process-wide handlers, wrapped once: a MuJoCo error (after which MuJoCo would exit the
// process) becomes a RunError; a MuJoCo warning is collected for the run's engine_info.

#include <string>
#include <vector>

namespace slidelab {

// Installs the handlers once per process (thread safe).
void EnsureMujocoHandlers();

// The warnings MuJoCo reported on this thread since the last call, which clears them.
std::vector<std::string> TakeMujocoWarnings();
void AddMujocoWarning(const std::string& warning);

}  // namespace slidelab
