// The entry point of the module slidelab_engine_mujoco.so (engines/api/engine_module.h).
#include "engines/api/engine_module.h"
#include "engines/mujoco/mujoco_engine.h"

SLIDELAB_ENGINE_MODULE(mujoco, slidelab::MakeMujocoEngine)
