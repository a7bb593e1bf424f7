#include "engines/mujoco/factory.h"

#include "engines/mujoco/mujoco_engine.h"

namespace slidelab {

EngineEntry MujocoEngineEntry() {
  EngineEntry entry = MujocoEntryWithoutEngine();
  entry.description = MujocoEngineDescription();
  entry.make = [] { return MakeMujocoEngine(); };
  return entry;
}

}  // namespace slidelab
