#include "engines/ode/factory.h"

#include "engines/api/engine_module.h"
#include "engines/ode/ode_config.h"

namespace slidelab {

// From the build's configuration: `slidelab engines` prints it without loading the engine.
std::string OdeEngineDescription() {
  return "ODE " SLIDELAB_ODE_VERSION " rigid bodies and slider joints (double precision) on a kinematic table, "
         "static/kinetic friction emulated";
}

// The adapter is the module slidelab_engine_ode.so (or linked into the program), opened when the
// engine is first asked for: building the entry loads none of the engine's libraries.
EngineEntry OdeEngineEntry() {
  EngineEntry entry = OdeEntryWithoutEngine();
  entry.description = OdeEngineDescription();
  entry.make = [] { return MakeEngineFromModule("ode"); };
  return entry;
}

}  // namespace slidelab
