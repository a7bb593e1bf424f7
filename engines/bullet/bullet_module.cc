// The entry point of the module slidelab_engine_bullet.so (engines/api/engine_module.h).
#include "engines/api/engine_module.h"
#include "engines/bullet/bullet_engine.h"

SLIDELAB_ENGINE_MODULE(bullet, slidelab::MakeBulletEngine)
