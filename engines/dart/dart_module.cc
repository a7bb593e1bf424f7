// The entry point of the module slidelab_engine_dart.so (engines/api/engine_module.h).
#include "engines/api/engine_module.h"
#include "engines/dart/dart_engine.h"

SLIDELAB_ENGINE_MODULE(dart, slidelab::MakeDartEngine)
