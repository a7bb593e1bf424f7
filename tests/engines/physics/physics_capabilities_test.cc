// What the physics engines refuse, and how (engines/physics/physics_capabilities.h): Engine::Run throws
// UnsupportedError with the reason, and `slidelab run` exits 3 (docs/physics.md: exit codes).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/base/error.h"
#include "core/io/scenario_loader.h"
#include "engines/builtin_engines.h"
#include "tests/engines/physics/physics_test_support.h"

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
  return LoadScenarioFromText(text, "velocity_dependent_block.yaml", ".", BuiltinScenarioSections());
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
  const auto folder = std::filesystem::temp_directory_path() / ("slidelab_capabilities_" + engine + "_" + std::to_string(::getpid()));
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

// An engine that cannot rock its base (mujoco: docs/engines.md) must refuse it with the reason, naming
// the key, rather than run the rotation-free base under the rocking one's name.
bool RefusesARockingBase(const Engine& engine, const Scenario& scenario) {
  const auto refusal = engine.CannotRun(scenario);
  if (!refusal) return false;
  EXPECT_NE(refusal->find("base_rotation"), std::string::npos) << *refusal;
  EXPECT_THROW(engine.Run(scenario), UnsupportedError);
  return true;
}

TEST_P(PhysicsCapabilities, ARockingBaseRunsAndSaysItDiffersFromTheNativeModel) {
  const Scenario scenario = LoadTestScenario(
      "scenarios/botero_romo_free.yaml", {"engines." + engine + ".base_rotation=free", "excitation.duration=2.0"});
  if (RefusesARockingBase(Get(), scenario)) return;
  const Result result = Get().Run(scenario);
  ASSERT_TRUE(result.engine_info.contains("differs_from_native"));
  EXPECT_NE(result.engine_info["differs_from_native"].get<std::string>().find("rock"), std::string::npos);
  // The default, rotation-free base has no such note.
  const Result native_like = Get().Run(LoadTestScenario("scenarios/botero_romo_free.yaml", {"excitation.duration=2.0"}));
  EXPECT_FALSE(native_like.engine_info.contains("differs_from_native"));
}

TEST_P(PhysicsCapabilities, ARockingBaseThatCannotTipSlidesAsTheFlatOne) {
  // The study's base cannot tip in its first 4 s: tipping needs an overturning moment above
  // M_t g b / 2 = 53.3 kg x 9.81 x 0.30 m = 157 N m, and the plates' inertia gives at most
  // sum m_i |a_i| h_i = 4.44 kg x (5 x 0.25 + 7 x 0.5 + 10 x 0.75) m2/s2 = 54 N m. So a base free
  // to rock stays flat on its four corners and must slide as the rotation-free one, up to the
  // contact's compliance: 1e-5 m, 4e-4 of the 24.8 mm peak (measured 2.4e-6 m bullet, 3e-8 m ode).
  const std::vector<std::string> first_4_s = {"excitation.duration=4.0"};
  std::vector<std::string> rocking = first_4_s;
  rocking.push_back("engines." + engine + ".base_rotation=free");
  if (RefusesARockingBase(Get(), LoadTestScenario("scenarios/botero_romo_free.yaml", rocking))) return;
  const Result flat = Get().Run(LoadTestScenario("scenarios/botero_romo_free.yaml", first_4_s));
  const Result free = Get().Run(LoadTestScenario("scenarios/botero_romo_free.yaml", rocking));
  const auto& s_flat = flat.column("sliding_disp");
  const auto& s_free = free.column("sliding_disp");
  ASSERT_EQ(s_flat.size(), s_free.size());
  double worst = 0.0;
  for (std::size_t r = 0; r < s_flat.size(); ++r) worst = std::max(worst, std::abs(s_free[r] - s_flat[r]));
  EXPECT_LT(worst, 1e-5) << engine;
  // Every slip start and end of the flat base, within 5 steps (0.5 ms, the agreement suite's bound;
  // bullet's slip starts come up to 0.4 ms later on the corner contacts). Bullet's floating base
  // also loses most of its normal force for single steps (once to 34 N of 523 N), which interrupts
  // a slip: an end and a restart in the same direction under 1 ms apart, not counted here.
  std::vector<Event> kept;
  for (std::size_t k = 0; k < free.events.size(); ++k) {
    const Event& e = free.events[k];
    const bool interruption = k + 1 < free.events.size() && e.kind == EventKind::kSlipEnd &&
                              free.events[k + 1].kind == EventKind::kSlipStart &&
                              free.events[k + 1].direction == e.direction && free.events[k + 1].time - e.time < 1e-3;
    if (interruption) {
      ++k;
      continue;
    }
    kept.push_back(e);
  }
  ASSERT_EQ(kept.size(), flat.events.size()) << engine;
  for (std::size_t k = 0; k < kept.size(); ++k) {
    EXPECT_EQ(kept[k].kind, flat.events[k].kind) << engine << " event " << k;
    EXPECT_NEAR(kept[k].time, flat.events[k].time, 5e-4) << engine << " event " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(CompiledPhysicsEngines, PhysicsCapabilities, ::testing::ValuesIn(CompiledPhysicsEngines()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace slidelab
