#include "engines/simbody/factory.h"
#include "engines/physics/physics_agreement.h"
#include "engines/simbody/simbody_settings.h"

namespace slidelab {

EngineEntry SimbodyEntryWithoutEngine() {
  EngineEntry entry;
  entry.name = "simbody";
  entry.kind = EngineKind::kPhysics;
  entry.sections = {SimbodySection()};
  entry.agreement_tolerances = PhysicsAgreementTolerances();
  return entry;
}

}  // namespace slidelab
