#pragma once
// The mujoco engine: the scenario through MuJoCo's generalized-coordinate model (mujoco_world.h),
// driven by the engine-neutral physics driver (engines/physics/physics_run.h).

#include <memory>

#include "engines/api/engine.h"

namespace slidelab {

std::unique_ptr<Engine> MakeMujocoEngine();

}  // namespace slidelab
