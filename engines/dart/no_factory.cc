#include "engines/dart/factory.h"

namespace slidelab {

EngineEntry DartEngineEntry() {
  EngineEntry entry = DartEntryWithoutEngine();
  entry.description = "the dart physics engine (not in this build)";
  entry.not_compiled_reason = "configured with -DSLIDELAB_WITH_DART=OFF (scripts/setup.sh --with-dart turns it on)";
  return entry;
}

}  // namespace slidelab
