// The entry point of the module slidelab_engine_simbody.so (engines/api/engine_module.h).
#include "engines/api/engine_module.h"
#include "engines/simbody/simbody_engine.h"

SLIDELAB_ENGINE_MODULE(simbody, slidelab::MakeSimbodyEngine)
