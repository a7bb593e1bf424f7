// What the physics engines refuse, and how (engines/physics/physics_capabilities.h): Engine::Run throws
// UnsupportedError with the reason, and `slidelab run` exits 3 (DESIGN.md: exit codes).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/scenario_loader.h"
#include "tests/engines/physics_test_support.h"

namespace slidelab {
namespace {

using testing::CompiledPhysicsEngines;
using testing::LoadTestScenario;

const char* const kVelocityDependentBlock = R"(
name: velocity_dependent_block
body:
  kind: rigid
  base: {mass: 1.0, size: [0.1, 0.1, 0.05]}
interface:
  condition: free
  friction: {law: velocity-dependent, fast: 0.4, slow: 0.3, rate: 20.0}
excitation: {kind: sine, frequency: 1.4, amplitude: 4.64, duration: 1.0, ramp: 0.0}
)";

Scenario FromText(const std::string& text) {
  EngineRegistry::Global();
  return LoadScenarioFromText(text, "velocity_dependent_block.yaml", ".");
}

class PhysicsCapabilities : public ::testing::TestWithParam<std::string> {
 protected:
  const std::string engine = GetParam();
  const Engine& Get() const { return EngineRegistry::Global().Get(engine); }
};

// The message a caller (and the user, through run) sees when Run refuses.
std::string RefusalOf(const Engine& engine, const Scenario& scenario) {
  try {
    engine.Run(scenario);
  } catch (const UnsupportedError& error) {
    return error.what();
  }
  return "";
}

TEST_P(PhysicsCapabilities, RefusesTheVelocityDependentLawWithTheReason) {
  const Scenario scenario = FromText(kVelocityDependentBlock);
  ASSERT_TRUE(Get().CannotRun(scenario));
  const std::string message = RefusalOf(Get(), scenario);
  EXPECT_NE(message.find("velocity-dependent friction law is not emulated"), std::string::npos) << message;
  EXPECT_NE(message.find("engine " + engine), std::string::npos) << message;
}

TEST_P(PhysicsCapabilities, RefusesDownslopeOnlySliding) {
  const Scenario scenario = LoadTestScenario("scenarios/engines/rigid_block_slides.yaml",
                                             {"interface.sliding=downslope-only", "interface.incline_deg=10"});
  const std::string message = RefusalOf(Get(), scenario);
  EXPECT_NE(message.find("downslope-only sliding"), std::string::npos) << message;
}

TEST_P(PhysicsCapabilities, AWeldedBaseIgnoresTheFrictionLaw) {
  // A fixed base never slides, so neither refusal applies to it.
  const Scenario scenario = LoadTestScenario("scenarios/botero_romo_fixed.yaml", {"interface.sliding=downslope-only"});
  EXPECT_FALSE(Get().CannotRun(scenario));
}

TEST_P(PhysicsCapabilities, AStepThatDoesNotDivideTheOutputStepIsBadInput) {
  const std::string key = "engines." + engine + ".step";
  const Scenario scenario = LoadTestScenario("scenarios/engines/rigid_block_slides.yaml", {key + "=3e-4"});
  try {
    Get().Run(scenario);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(key + " (0.0003 s) must divide simulation.output_dt (0.001 s)"),
              std::string::npos)
        << error.what();
  }
}

TEST_P(PhysicsCapabilities, RunExitsThreeWithTheReason) {
  const auto folder = std::filesystem::temp_directory_path() / ("slidelab_capabilities_" + engine);
  std::filesystem::create_directories(folder);
  const auto scenario = folder / "velocity_dependent_block.yaml";
  std::ofstream(scenario) << kVelocityDependentBlock;
  const std::string log = (folder / "stderr.txt").string();
  const std::string command = std::string(SLIDELAB_BINARY) + " run " + scenario.string() + " --engines " + engine +
                              " --out " + (folder / "out").string() + " > /dev/null 2> " + log;
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("velocity-dependent friction law is not emulated"), std::string::npos) << text;
  std::filesystem::remove_all(folder);
}

TEST_P(PhysicsCapabilities, ARockingBaseRunsAndSaysItDiffersFromTheNativeModel) {
  const Scenario scenario = LoadTestScenario(
      "scenarios/botero_romo_free.yaml", {"engines." + engine + ".base_rotation=free", "excitation.duration=2.0"});
  const Result result = Get().Run(scenario);
  ASSERT_TRUE(result.engine_info.contains("differs_from_native"));
  EXPECT_NE(result.engine_info["differs_from_native"].get<std::string>().find("rock"), std::string::npos);
  // The default, rotation-free base has no such note.
  const Result native_like = Get().Run(LoadTestScenario("scenarios/botero_romo_free.yaml", {"excitation.duration=2.0"}));
  EXPECT_FALSE(native_like.engine_info.contains("differs_from_native"));
}

INSTANTIATE_TEST_SUITE_P(CompiledPhysicsEngines, PhysicsCapabilities, ::testing::ValuesIn(CompiledPhysicsEngines()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace slidelab
