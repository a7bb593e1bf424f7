#pragma once
#include "engines/api/engine_registry.h"

namespace slidelab {
// The ode engine's registry entry: the adapter when compiled in (factory.cc), else a stub that says
// so by name (no_factory.cc).
EngineEntry OdeEngineEntry();
// What the two share (ode_entry.cc): name, kind, settings section, compare's tolerances, plot style.
EngineEntry OdeEntryWithoutEngine();
// The compiled adapter's description with its library's version (factory.cc), which `slidelab engines`
// prints and the adapter's Engine::description returns.
std::string OdeEngineDescription();
}  // namespace slidelab
