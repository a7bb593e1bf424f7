#pragma once
// The ode engine: the scenario through ODE's rigid bodies and joints (ode_world.h), driven by the
// engine-neutral physics driver (engines/physics/physics_run.h).

#include <memory>

#include "engines/api/engine.h"

namespace slidelab {

std::unique_ptr<Engine> MakeOdeEngine();

}  // namespace slidelab
