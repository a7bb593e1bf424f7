#include "engines/bullet/factory.h"

#include "engines/bullet/bullet_engine.h"
#include "engines/bullet/bullet_settings.h"

namespace slidelab {

EngineEntry BulletEngineEntry() {
  EngineEntry entry;
  entry.name = "bullet";
  entry.description = BulletEngineDescription();
  entry.make = [] { return MakeBulletEngine(); };
  entry.sections = {BulletSection()};
  return entry;
}

}  // namespace slidelab
