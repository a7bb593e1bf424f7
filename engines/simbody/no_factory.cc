#include "engines/simbody/factory.h"

namespace slidelab {

EngineEntry SimbodyEngineEntry() {
  EngineEntry entry = SimbodyEntryWithoutEngine();
  entry.description = "the simbody physics engine (not in this build)";
  entry.not_compiled_reason = "configured with -DSLIDELAB_WITH_SIMBODY=OFF";
  return entry;
}

}  // namespace slidelab
