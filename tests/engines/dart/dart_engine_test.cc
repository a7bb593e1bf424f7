// What only the dart adapter does (engines/dart/), beside the tests every physics engine shares
// (tests/engines/physics): its contact's CFM (DART's default creeps), its two LCP solvers, its
// process-wide contact parameters, and Bullet in the same process (docs/engines.md).
#include <gtest/gtest.h>

#include <memory>

#include "core/base/error.h"
#include "engines/dart/dart_settings.h"
#include "engines/dart/dart_world.h"
#include "engines/physics/physics_plan.h"
#include "tests/engines/physics/physics_test_support.h"

namespace slidelab {
namespace {

using testing::LoadTestScenario;
using testing::MaxAbs;
using testing::PeakToPeak;
using testing::RunEngine;

const char* const kRigidBlock = "scenarios/engines/rigid_block_slides.yaml";

TEST(DartEngine, ABlockBelowItsYieldHoldsAtTheDefaultCfmAndCreepsAtDartsOwn) {
  // 3.0 m/s2 peak < yield 3.236 m/s2: the exact solution never slides.
  const Scenario held = LoadTestScenario(kRigidBlock, {"excitation.amplitude=3.0"});
  // m: measured 6.8e-14 m at the default cfm 1e-9; 1e-12 m is far below any creep that matters and
  // a decade above the measured one.
  EXPECT_LT(MaxAbs(RunEngine("dart", held).column("sliding_disp")), 1e-12);
  // DART's own default cfm, 1e-5: the LCP gives the friction row's diagonal 1 + 1e-5, so each step the
  // base keeps that fraction of the velocity change that sticking needs, and creeps in proportion to
  // the cfm (measured 6.8e-10 m; 6.8e-8 m at 1e-3). 1e-10 m separates it from the default by decades.
  const Scenario dart_default = LoadTestScenario(kRigidBlock, {"excitation.amplitude=3.0", "engines.dart.cfm=1e-5"});
  EXPECT_GT(MaxAbs(RunEngine("dart", dart_default).column("sliding_disp")), 1e-10);
}

TEST(DartEngine, PgsSolvesTheSameSlidingAsDantzig) {
  const Scenario dantzig = LoadTestScenario(kRigidBlock);
  const Scenario pgs = LoadTestScenario(kRigidBlock, {"engines.dart.lcp_solver=pgs"});
  const Result a = RunEngine("dart", dantzig);
  const Result b = RunEngine("dart", pgs);
  const double ptp = PeakToPeak(a.column("sliding_disp"));
  ASSERT_GT(ptp, 1e-3);  // m: the block slides (26 mm peak to peak)
  // 1: one contact point with three rows is solved to PGS's tolerance in a few sweeps; 1e-4 of the
  // peak-to-peak is the shared suite's rigid-block bound (0.3 %) divided by 30.
  EXPECT_LT(std::abs(PeakToPeak(b.column("sliding_disp")) - ptp) / ptp, 1e-4);
  EXPECT_EQ(b.engine_info["settings"]["lcp_solver"], "pgs");
}

TEST(DartEngine, FclCollisionGivesTheSameSlidingAsDartsOwn) {
  const Result a = RunEngine("dart", LoadTestScenario(kRigidBlock));
  const Result b = RunEngine("dart", LoadTestScenario(kRigidBlock, {"engines.dart.collision=fcl"}));
  const double ptp = PeakToPeak(a.column("sliding_disp"));
  // 1: the same box-box contact, a flat face on a flat face, from another detector.
  EXPECT_LT(std::abs(PeakToPeak(b.column("sliding_disp")) - ptp) / ptp, 1e-4);
}

TEST(DartEngine, TwoLiveWorldsMustShareTheProcessWideContactParameters) {
  const Scenario scenario = LoadTestScenario(kRigidBlock);
  DartSettings first = ReadDartSettings(scenario);
  const PhysicsPlan plan = BuildPhysicsPlan(scenario, first.step, "engines.dart.step");
  DartSettings other = first;
  other.cfm = 1e-5;
  {
    DartWorld world(plan, first, 0.0, 0.0);
    try {
      DartWorld clash(plan, other, 0.0, 0.0);
      FAIL() << "a second world with another cfm was built while the first was alive";
    } catch (const RunError& error) {
      EXPECT_NE(std::string(error.what()).find("engines.dart.cfm"), std::string::npos) << error.what();
    }
    DartWorld same(plan, first, 0.0, 0.0);  // the same parameters: allowed
  }
  DartWorld later(plan, other, 0.0, 0.0);  // once the first is gone: allowed
}

#ifdef SLIDELAB_TEST_WITH_BULLET
// Debian's DART has a Bullet collision module built on single-precision Bullet; the bullet engine
// links double-precision Bullet. The dart engine links neither DART's Bullet module nor Bullet, so
// both run in one process and each gives the exact sliding (the rigid block: 0.3 % is the issue's
// bound on the exact solution; both measured < 0.001 %).
TEST(DartEngine, RunsBesideBulletInOneProcess) {
  const Scenario scenario = LoadTestScenario(kRigidBlock);
  const double exact = PeakToPeak(RunEngine("coupled", scenario).column("sliding_disp"));
  const double bullet = PeakToPeak(RunEngine("bullet", scenario).column("sliding_disp"));
  const double dart = PeakToPeak(RunEngine("dart", scenario).column("sliding_disp"));
  const double bullet_again = PeakToPeak(RunEngine("bullet", scenario).column("sliding_disp"));
  EXPECT_LT(std::abs(bullet - exact) / exact, 3e-3);
  EXPECT_LT(std::abs(dart - exact) / exact, 3e-3);
  EXPECT_EQ(bullet, bullet_again);  // bullet after dart: bit for bit what it gave before
}
#endif

}  // namespace
}  // namespace slidelab
