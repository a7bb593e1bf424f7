#include "engines/bullet/factory.h"
#include "engines/bullet/bullet_settings.h"
#include "engines/physics/physics_agreement.h"

namespace slidelab {

EngineEntry BulletEntryWithoutEngine() {
  EngineEntry entry;
  entry.name = "bullet";
  entry.kind = EngineKind::kPhysics;
  entry.sections = {BulletSection()};
  entry.agreement_tolerances = PhysicsAgreementTolerances();
  return entry;
}

}  // namespace slidelab
