#pragma once
// The physics engines the configure compiled in, from SLIDELAB_COMPILED_PHYSICS_ENGINES (e.g.
// "bullet,ode"), which the including test's CMake defines (engines/CMakeLists.txt sets the list).
#include <set>
#include <sstream>
#include <string>

namespace slidelab {

inline std::set<std::string> CompiledPhysicsEngines() {
  std::set<std::string> names;
  std::stringstream in(SLIDELAB_COMPILED_PHYSICS_ENGINES);
  std::string name;
  while (std::getline(in, name, ',')) {
    if (!name.empty()) names.insert(name);
  }
  return names;
}

}  // namespace slidelab
