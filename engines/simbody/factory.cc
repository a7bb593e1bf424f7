#include "engines/simbody/factory.h"

#include "engines/api/engine_module.h"
#include "engines/simbody/simbody_config.h"

namespace slidelab {

// From the build's configuration: `slidelab engines` prints it without loading the engine.
std::string SimbodyEngineDescription() {
  return "Simbody " SLIDELAB_SIMBODY_VERSION " multibody tree (double precision) on sliders, friction through a "
         "constraint's multiplier, static/kinetic friction emulated";
}

// The adapter is the module slidelab_engine_simbody.so (or linked into the program), opened when the
// engine is first asked for: building the entry loads none of the engine's libraries.
EngineEntry SimbodyEngineEntry() {
  EngineEntry entry = SimbodyEntryWithoutEngine();
  entry.description = SimbodyEngineDescription();
  entry.make = [] { return MakeEngineFromModule("simbody"); };
  return entry;
}

}  // namespace slidelab
