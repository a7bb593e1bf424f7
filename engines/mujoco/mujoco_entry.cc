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
  entry.plot_colour = "#8c564b";
  entry.plot_dash = "6";
  return entry;
}

}  // namespace slidelab
