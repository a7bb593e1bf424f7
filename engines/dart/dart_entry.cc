#include "engines/dart/dart_settings.h"
#include "engines/dart/factory.h"
#include "engines/physics/physics_agreement.h"

namespace slidelab {

EngineEntry DartEntryWithoutEngine() {
  EngineEntry entry;
  entry.name = "dart";
  entry.kind = EngineKind::kPhysics;
  entry.sections = {DartSection()};
  entry.agreement_tolerances = PhysicsAgreementTolerances();
  entry.plot_colour = "#bcbd22";
  entry.plot_dash = "6";
  return entry;
}

}  // namespace slidelab
