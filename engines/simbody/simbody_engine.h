#pragma once
// The simbody engine: the scenario through Simbody's multibody tree (simbody_world.h), driven by the
// engine-neutral physics driver (engines/physics/physics_run.h).

#include <memory>
#include <string>

#include "engines/api/engine.h"

namespace slidelab {

std::unique_ptr<Engine> MakeSimbodyEngine();

}  // namespace slidelab
