#include "engines/bullet/factory.h"

#include "engines/api/engine_module.h"
#include "engines/bullet/bullet_config.h"

namespace slidelab {

// From the build's configuration: `slidelab engines` prints it without loading the engine.
std::string BulletEngineDescription() {
  return "Bullet " SLIDELAB_BULLET_VERSION " Featherstone multibody (double precision) on a kinematic table, "
         "static/kinetic friction emulated";
}

// The adapter is the module slidelab_engine_bullet.so (or linked into the program), opened when the
// engine is first asked for: building the entry loads none of the engine's libraries.
EngineEntry BulletEngineEntry() {
  EngineEntry entry = BulletEntryWithoutEngine();
  entry.description = BulletEngineDescription();
  entry.make = [] { return MakeEngineFromModule("bullet"); };
  return entry;
}

}  // namespace slidelab
