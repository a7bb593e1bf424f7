#include "engines/native/native_engines.h"

namespace slidelab {

EngineEntry NewmarkEngineEntry();
EngineEntry DecoupledEngineEntry();
EngineEntry CoupledEngineEntry();

std::vector<EngineEntry> NativeEngineEntries() {
  return {NewmarkEngineEntry(), DecoupledEngineEntry(), CoupledEngineEntry()};
}

}  // namespace slidelab
