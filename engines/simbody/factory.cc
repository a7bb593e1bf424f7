#include "engines/simbody/factory.h"

#include "engines/simbody/simbody_engine.h"

namespace slidelab {

EngineEntry SimbodyEngineEntry() {
  EngineEntry entry = SimbodyEntryWithoutEngine();
  entry.description = SimbodyEngineDescription();
  entry.make = [] { return MakeSimbodyEngine(); };
  return entry;
}

}  // namespace slidelab
