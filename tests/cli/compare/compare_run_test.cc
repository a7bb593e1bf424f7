// One scenario of slidelab compare against a registry of the test's own (cli/compare/compare_run.h): an
// engine that is known but not compiled in, or that refuses the scenario, is skipped with its
// reason and never replaced; a reference that cannot run stops the comparison with
// UnsupportedError, which the command turns into exit 3. A local registry with stub entries makes
// these tests independent of which physics engines this build has.
#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/compare/compare_run.h"
#include "core/base/error.h"
#include "core/io/scenario_loader.h"
#include "engines/native/native_engines.h"
#include "tests/support/slidelab_process.h"
#include "engines/builtin_engines.h"

namespace slidelab::cli {
namespace {

using testing_cli::SourcePath;
using testing_cli::TestFolder;

// Refuses every scenario, as a physics engine refuses downslope-only sliding.
class RefusingEngine : public Engine {
 public:
  std::string name() const override { return "refusing"; }
  std::string description() const override { return "a stub that cannot run any scenario"; }
  std::optional<std::string> CannotRun(const Scenario&) const override {
    return std::string("the refusing engine cannot impose anything");
  }

 protected:
  Result DoRun(const Scenario&, RunProgress&) const override { throw RunError("the refusing engine must never run"); }
};

class CompareRunWithStubEngines : public ::testing::Test {
 protected:
  CompareRunWithStubEngines() {
    for (auto& entry : NativeEngineEntries()) registry_.Add(std::move(entry));
    EngineEntry warp;
    warp.name = "warp";
    warp.description = "a physics engine this build leaves out";
    warp.kind = EngineKind::kPhysics;
    warp.not_compiled_reason = "configured with -DSLIDELAB_WITH_WARP=OFF";
    registry_.Add(warp);
    EngineEntry refusing;
    refusing.name = "refusing";
    refusing.description = "a stub";
    refusing.make = [] { return std::unique_ptr<Engine>(new RefusingEngine()); };
    registry_.Add(refusing);
    scenario_ = LoadScenario(SourcePath("scenarios/agreement/rigid_stick.yaml"), BuiltinScenarioSections());
  }

  static const EngineOutcome& Outcome(const CompareRun& run, const std::string& engine) {
    for (const auto& outcome : run.engines) {
      if (outcome.engine == engine) return outcome;
    }
    throw std::runtime_error("no outcome for " + engine);
  }

  EngineRegistry registry_;
  Scenario scenario_;
};

TEST_F(CompareRunWithStubEngines, AnEngineNotCompiledIsListedAsSkippedWithItsReason) {
  const TestFolder folder("compare_run_not_compiled");
  const CompareRun run = CompareScenario(registry_, scenario_, "", {"coupled", "newmark", "warp"}, folder);
  const EngineOutcome& warp = Outcome(run, "warp");
  EXPECT_EQ(warp.status, EngineStatus::kSkipped);
  EXPECT_FALSE(warp.result.has_value());
  const std::string reason = "the warp engine was not compiled in (configured with -DSLIDELAB_WITH_WARP=OFF)";
  EXPECT_EQ(warp.reason.rfind(reason, 0), 0u) << warp.reason;
  // A skipped engine is not a failure: newmark's tolerances are still judged, and met.
  EXPECT_EQ(Outcome(run, "newmark").status, EngineStatus::kRan);
  EXPECT_EQ(OverallVerdict(run), "PASS");

  const std::string md = CompareMarkdown(run);
  EXPECT_NE(md.find("## Skipped engines\n\n- warp (skipped): " + reason), std::string::npos) << md;
  const nlohmann::ordered_json report = CompareJson(run);
  bool listed = false;
  for (const auto& entry : report["engines"]) {
    if (entry["engine"] != "warp") continue;
    listed = true;
    EXPECT_EQ(entry["status"], "skipped");
    EXPECT_EQ(entry["reason"], warp.reason);
  }
  EXPECT_TRUE(listed);
}

TEST_F(CompareRunWithStubEngines, AnEngineThatCannotRunTheScenarioIsListedAsSkippedWithItsReason) {
  const TestFolder folder("compare_run_refused");
  const CompareRun run = CompareScenario(registry_, scenario_, "", {"coupled", "refusing"}, folder);
  const EngineOutcome& refusing = Outcome(run, "refusing");
  EXPECT_EQ(refusing.status, EngineStatus::kSkipped);
  EXPECT_NE(refusing.reason.find("the refusing engine cannot impose anything"), std::string::npos) << refusing.reason;
  EXPECT_NE(CompareMarkdown(run).find("- refusing (skipped): " + refusing.reason), std::string::npos);
}

TEST_F(CompareRunWithStubEngines, AReferenceThatIsNotCompiledStopsTheComparisonAsUnsupported) {
  const TestFolder folder("compare_run_reference");
  try {
    CompareScenario(registry_, scenario_, "warp", {"newmark"}, folder);
    FAIL() << "expected UnsupportedError (exit 3)";
  } catch (const UnsupportedError& error) {
    EXPECT_NE(std::string(error.what()).find("agreement_rigid_stick: the reference engine warp did not run, so nothing "
                                             "can be compared (the warp engine was not compiled in"),
              std::string::npos)
        << error.what();
    EXPECT_NE(std::string(error.what()).find("; choose another with --reference"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace slidelab::cli
