#pragma once
// The physics engines the configure compiled in, from SLIDELAB_COMPILED_PHYSICS_ENGINES (e.g.
// "bullet,ode"), which the including test's CMake defines (engines/CMakeLists.txt sets the list).
#include <set>
#include <string>
#include <utility>

#include "core/base/text_split.h"

namespace slidelab {

inline std::set<std::string> CompiledPhysicsEngines() {
  std::set<std::string> names;
  for (std::string& name : SplitCsvLine(SLIDELAB_COMPILED_PHYSICS_ENGINES)) {
    if (!name.empty()) names.insert(std::move(name));  // "" (no engine) is one empty cell
  }
  return names;
}

}  // namespace slidelab
