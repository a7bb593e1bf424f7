#pragma once
#include "engines/api/engine_registry.h"

namespace slidelab {
// The bullet engine's registry entry: the adapter when compiled in (factory.cc), else a stub that says
// so by name (no_factory.cc).
EngineEntry BulletEngineEntry();
// What the two share (bullet_entry.cc): name, kind, settings section, compare's tolerances, plot style.
EngineEntry BulletEntryWithoutEngine();
// The compiled adapter's description with its library's version (factory.cc), which `slidelab engines`
// prints and the adapter's Engine::description returns.
std::string BulletEngineDescription();
}  // namespace slidelab
