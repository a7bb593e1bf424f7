#include "engines/builtin_engines.h"

#include "engines/bullet/factory.h"
#include "engines/native/native_engines.h"
#include "engines/ode/factory.h"

namespace slidelab {

void RegisterBuiltinEngines(EngineRegistry* registry) {
  for (auto& entry : NativeEngineEntries()) registry->Add(std::move(entry));
  registry->Add(BulletEngineEntry());
  registry->Add(OdeEngineEntry());
}

}  // namespace slidelab
