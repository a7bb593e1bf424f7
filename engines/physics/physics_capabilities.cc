#include "engines/physics/physics_capabilities.h"

namespace slidelab {

std::optional<std::string> PhysicsEngineCannotRun(const std::string& engine, const Scenario& scenario) {
  const bool free_base = scenario.interface.condition == InterfaceCondition::kFree;
  if (free_base && scenario.interface.friction.law == FrictionLaw::kVelocityDependent) {
    return "the velocity-dependent friction law is not emulated by the " + engine +
           " engine (it has one Coulomb coefficient per contact; only mu_s > mu_k is emulated); use a native engine";
  }
  if (free_base && scenario.interface.sliding == SlidingDirection::kDownslopeOnly) {
    return "downslope-only sliding (interface.sliding: downslope-only) cannot be imposed on the " + engine +
           " engine's two-way contact; use a native engine";
  }
  if (scenario.body.kind == BodyKind::kLumped && scenario.body.plates.empty()) {
    return "a lumped body needs at least one plate for the " + engine + " engine";
  }
  return std::nullopt;
}

}  // namespace slidelab
