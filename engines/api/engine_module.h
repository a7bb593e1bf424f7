#pragma once
// A physics engine's adapter is a shared module (slidelab_engine_<name>.so beside the executable),
// opened the first time the engine is made, so a command that runs no physics engine loads no physics
// library (issue 18: the dynamic loader's relocations of Bullet, ODE, MuJoCo, Simbody and DART were
// most of slidelab's start-up). Programs that link an adapter directly (the tests, the benchmarks,
// the Python module: engines/linked_engines.cc) register it here and no module is opened for it.

#include <memory>
#include <string>

#include "engines/api/engine.h"

namespace slidelab {

using EngineMaker = std::unique_ptr<Engine> (*)();

// The engine `name`: the maker linked into this program if one was registered, else the module's
// (opened once per process, never closed). Throws UnsupportedError naming the module's file and
// dlerror() when the module cannot be opened or has no entry point (exit 3: the engine cannot run here).
std::unique_ptr<Engine> MakeEngineFromModule(const std::string& name);

// Where the module of `name` is looked for: the folder of the running executable (/proc/self/exe),
// so a build folder works without installing.
std::string EngineModulePath(const std::string& name);

// Registers an adapter linked into this program (call before the engine is first made).
void LinkEngine(const std::string& name, EngineMaker make);

}  // namespace slidelab

// The entry point every module defines (engines/<name>/<name>_module.cc), by name so that the adapters
// linked together into one program do not clash: slidelab_make_engine_<name>.
#define SLIDELAB_ENGINE_MODULE(name, make)                                      \
  extern "C" __attribute__((visibility("default"))) slidelab::Engine* slidelab_make_engine_##name() { \
    return make().release();                                                    \
  }
