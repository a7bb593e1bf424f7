// The physics engines are in the registry exactly when their CMake switches are on; one that is not
// compiled in says so by name and which option left it out (docs/physics.md: never silently replaced).
#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>

#include "core/base/error.h"
#include "engines/api/engine_registry.h"
#include "tests/support/compiled_engines.h"
#include "tests/support/registry_engines.h"

namespace slidelab {
namespace {

void ExpectAvailability(const std::string& name, bool compiled) {
  const auto& registry = EngineRegistry::Global();
  ASSERT_TRUE(registry.known(name));
  EXPECT_EQ(registry.compiled(name), compiled) << name;
  if (compiled) {
    EXPECT_EQ(registry.Get(name).name(), name);
    return;
  }
  try {
    registry.Get(name);
    FAIL() << "expected UnsupportedError for " << name;
  } catch (const UnsupportedError& error) {
    EXPECT_NE(std::string(error.what()).find("the " + name + " engine was not compiled in"), std::string::npos)
        << error.what();
  }
}

TEST(EngineAvailability, EveryPhysicsEngineFollowsItsSwitch) {
  const std::set<std::string> configured = CompiledPhysicsEngines();
  for (const auto& name : testing::KnownEngines(EngineKind::kPhysics)) ExpectAvailability(name, configured.contains(name));
  // And each engine the configure compiled is registered as one.
  for (const auto& name : configured) {
    ASSERT_TRUE(EngineRegistry::Global().known(name)) << name;
    EXPECT_EQ(EngineRegistry::Global().Entry(name).kind, EngineKind::kPhysics) << name;
  }
}

}  // namespace
}  // namespace slidelab
