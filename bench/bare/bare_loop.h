#pragma once
// A physics engine's bare loop (issue 18): the model slidelab's adapter builds for a scenario, built
// directly with the engine's own API and stepped with nothing of slidelab's in the loop: no channel
// recording, no energy terms, no validity checks, no progress, no per-step state objects. Each step
// does only what the model itself needs: move the kinematic table, apply the rods' explicit K and C
// forces to the plates, and whatever the engine needs to hold the one friction coefficient (MuJoCo's
// dry-friction limit follows the normal force). The stick/slip emulation changes nothing when
// mu_s = mu_k, so the bare loops take only such scenarios.
//
// Adding an engine is one function: Prepare<Engine>BareLoop below, and one line in
// physics_bare_bench.cc's list.

#include <functional>
#include <string>
#include <vector>

#include "core/model/scenario.h"
#include "engines/physics/physics_plan.h"

namespace slidelab {

// What every bare loop is given, computed before the clock starts.
struct BareInput {
  PhysicsPlan plan;               // the adapter's plan at the engine's step
  std::vector<double> table_pos;  // m, the table's position at t = k h, k = 0 .. plan.steps + 1
};

// The state after plan.steps steps (the time of the adapter's last row), to check that the bare loop
// ran the adapter's model.
struct BareEnd {
  double sliding = 0.0;    // m, the base's displacement relative to the table since t = 0
  double top_plate = 0.0;  // m, the top plate relative to the base (0 without plates)
};

// Builds the world and steps it plan.steps + 1 times, as the adapter's driver does (the last row
// needs one step past it). Counted: the world's construction and every step; not counted: the plan
// and the table positions (BareInput).
using BareLoop = std::function<BareEnd()>;

// The table's position at every step of `plan`. Throws std::invalid_argument for a fixed base or
// mu_s != mu_k (no bare loop emulates stick/slip or a weld).
BareInput MakeBareInput(const Scenario& scenario, double step, const std::string& step_key);

// One per engine, each in its own file (bench/bare/<engine>_bare_loop.cc): reads the engine's settings
// from the scenario and returns its bare loop.
BareLoop PrepareBulletBareLoop(const Scenario& scenario);
BareLoop PrepareOdeBareLoop(const Scenario& scenario);
BareLoop PrepareMujocoBareLoop(const Scenario& scenario);
BareLoop PrepareDartBareLoop(const Scenario& scenario);
BareLoop PrepareSimbodyBareLoop(const Scenario& scenario);

}  // namespace slidelab
