#include "engines/dart/factory.h"
#include "engines/dart/dart_settings.h"
#include "engines/physics/physics_agreement.h"

namespace slidelab {

EngineEntry DartEntryWithoutEngine() {
  EngineEntry entry;
  entry.name = "dart";
  entry.kind = EngineKind::kPhysics;
  entry.sections = {DartSection()};
  entry.agreement_tolerances = PhysicsAgreementTolerances();
  return entry;
}

}  // namespace slidelab
