#include "engines/dart/factory.h"

#include "engines/dart/dart_engine.h"

namespace slidelab {

EngineEntry DartEngineEntry() {
  EngineEntry entry = DartEntryWithoutEngine();
  entry.description = DartEngineDescription();
  entry.make = [] { return MakeDartEngine(); };
  return entry;
}

}  // namespace slidelab
