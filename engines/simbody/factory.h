#pragma once
#include "engines/api/engine_registry.h"

namespace slidelab {
// The simbody engine's registry entry: the adapter when compiled in (factory.cc), else a stub that says
// so by name (no_factory.cc).
EngineEntry SimbodyEngineEntry();
// What the two share (simbody_entry.cc): name, kind, settings section, compare's tolerances, plot style.
EngineEntry SimbodyEntryWithoutEngine();
// The compiled adapter's description with its library's version (factory.cc), which `slidelab engines`
// prints and the adapter's Engine::description returns.
std::string SimbodyEngineDescription();
}  // namespace slidelab
