#pragma once
// The bullet engine: the scenario through Bullet's Featherstone multibody (bullet_world.h), driven by
// the engine-neutral physics driver (engines/physics/physics_run.h).

#include <memory>

#include "engines/api/engine.h"

namespace slidelab {

std::unique_ptr<Engine> MakeBulletEngine();

}  // namespace slidelab
