#include "engines/ode/factory.h"

#include "engines/ode/ode_engine.h"
#include "engines/ode/ode_settings.h"

namespace slidelab {

EngineEntry OdeEngineEntry() {
  EngineEntry entry;
  entry.name = "ode";
  entry.description = OdeEngineDescription();
  entry.make = [] { return MakeOdeEngine(); };
  entry.sections = {OdeSection()};
  return entry;
}

}  // namespace slidelab
