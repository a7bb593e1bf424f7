#include "engines/dart/factory.h"

#include "engines/api/engine_module.h"
#include "engines/dart/dart_config.h"

namespace slidelab {

// From the build's configuration: `slidelab engines` prints it without loading the engine.
std::string DartEngineDescription() {
  return "DART " SLIDELAB_DART_VERSION " skeletons (double precision) on a velocity-driven table joint, boxed-LCP "
         "contact, static/kinetic friction emulated";
}

// The adapter is the module slidelab_engine_dart.so (or linked into the program), opened when the
// engine is first asked for: building the entry loads none of the engine's libraries.
EngineEntry DartEngineEntry() {
  EngineEntry entry = DartEntryWithoutEngine();
  entry.description = DartEngineDescription();
  entry.make = [] { return MakeEngineFromModule("dart"); };
  return entry;
}

}  // namespace slidelab
