#pragma once
// The dart engine: the scenario through DART's generalized-coordinate skeletons and boxed-LCP
// contact (dart_world.h), driven by the engine-neutral physics driver (engines/physics/physics_run.h).

#include <memory>
#include <string>

#include "engines/api/engine.h"

namespace slidelab {

std::unique_ptr<Engine> MakeDartEngine();

}  // namespace slidelab
