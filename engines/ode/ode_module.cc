// The entry point of the module slidelab_engine_ode.so (engines/api/engine_module.h).
#include "engines/api/engine_module.h"
#include "engines/ode/ode_engine.h"

SLIDELAB_ENGINE_MODULE(ode, slidelab::MakeOdeEngine)
