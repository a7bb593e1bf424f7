#include "engines/ode/factory.h"
#include "engines/ode/ode_settings.h"
#include "engines/physics/physics_agreement.h"

namespace slidelab {

EngineEntry OdeEntryWithoutEngine() {
  EngineEntry entry;
  entry.name = "ode";
  entry.kind = EngineKind::kPhysics;
  entry.sections = {OdeSection()};
  entry.agreement_tolerances = PhysicsAgreementTolerances();
  return entry;
}

}  // namespace slidelab
