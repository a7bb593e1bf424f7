#include "engines/mujoco/mujoco_runtime.h"

#include <mujoco/mujoco.h>

#include <mutex>

#include "core/base/error.h"

namespace slidelab {

namespace {

thread_local std::vector<std::string> warnings;

// MuJoCo calls exit() when an error handler returns, so this one throws instead.
void OnMujocoError(const char* message) { throw RunError(std::string("MuJoCo error: ") + message); }

void OnMujocoWarning(const char* message) { warnings.push_back(std::string("MuJoCo warning: ") + message); }

}  // namespace

void EnsureMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = OnMujocoError;
    mju_user_warning = OnMujocoWarning;
  });
}

std::vector<std::string> TakeMujocoWarnings() {
  std::vector<std::string> taken;
  taken.swap(warnings);
  return taken;
}

void AddMujocoWarning(const std::string& warning) { warnings.push_back(warning); }

}  // namespace slidelab
