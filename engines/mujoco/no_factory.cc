#include "engines/mujoco/factory.h"

namespace slidelab {

EngineEntry MujocoEngineEntry() {
  EngineEntry entry = MujocoEntryWithoutEngine();
  entry.description = "the mujoco physics engine (not in this build)";
  entry.not_compiled_reason = "configured with -DSLIDELAB_WITH_MUJOCO=OFF";
  return entry;
}

}  // namespace slidelab
