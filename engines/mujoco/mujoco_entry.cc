#include "engines/mujoco/factory.h"
#include "engines/mujoco/mujoco_settings.h"
#include "engines/physics/physics_agreement.h"

namespace slidelab {

EngineEntry MujocoEntryWithoutEngine() {
  EngineEntry entry;
  entry.name = "mujoco";
  entry.kind = EngineKind::kPhysics;
  entry.sections = {MujocoSection()};
  entry.agreement_tolerances = PhysicsAgreementTolerances();
  return entry;
}

}  // namespace slidelab
