#include "engines/mujoco/factory.h"

#include "engines/api/engine_module.h"
#include "engines/mujoco/mujoco_config.h"

namespace slidelab {

// From the build's configuration: `slidelab engines` prints it without loading the engine.
std::string MujocoEngineDescription() {
  return "MuJoCo " SLIDELAB_MUJOCO_VERSION " generalized coordinates (double precision) on a driven table joint, "
         "soft contact, joint dry friction, static/kinetic friction emulated";
}

// The adapter is the module slidelab_engine_mujoco.so (or linked into the program), opened when the
// engine is first asked for: building the entry loads none of the engine's libraries.
EngineEntry MujocoEngineEntry() {
  EngineEntry entry = MujocoEntryWithoutEngine();
  entry.description = MujocoEngineDescription();
  entry.make = [] { return MakeEngineFromModule("mujoco"); };
  return entry;
}

}  // namespace slidelab
