// The compiled physics adapters linked into this program (the tests, the benchmarks, the Python
// module link the object library slidelab_linked_engines): registered before main, so the registry
// makes them directly and opens no module (engines/api/engine_module.h). The slidelab command does
// not link this file: it opens each engine's module when the engine is first asked for.
#include "engines/api/engine_module.h"
#ifdef SLIDELAB_LINKED_BULLET
#include "engines/bullet/bullet_engine.h"
#endif
#ifdef SLIDELAB_LINKED_ODE
#include "engines/ode/ode_engine.h"
#endif
#ifdef SLIDELAB_LINKED_MUJOCO
#include "engines/mujoco/mujoco_engine.h"
#endif
#ifdef SLIDELAB_LINKED_DART
#include "engines/dart/dart_engine.h"
#endif
#ifdef SLIDELAB_LINKED_SIMBODY
#include "engines/simbody/simbody_engine.h"
#endif

namespace slidelab {
namespace {

[[maybe_unused]] const bool kLinked = [] {
#ifdef SLIDELAB_LINKED_BULLET
  LinkEngine("bullet", &MakeBulletEngine);
#endif
#ifdef SLIDELAB_LINKED_ODE
  LinkEngine("ode", &MakeOdeEngine);
#endif
#ifdef SLIDELAB_LINKED_MUJOCO
  LinkEngine("mujoco", &MakeMujocoEngine);
#endif
#ifdef SLIDELAB_LINKED_DART
  LinkEngine("dart", &MakeDartEngine);
#endif
#ifdef SLIDELAB_LINKED_SIMBODY
  LinkEngine("simbody", &MakeSimbodyEngine);
#endif
  return true;
}();

}  // namespace
}  // namespace slidelab
