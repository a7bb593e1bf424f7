#pragma once
// The scenario as the native solver's problem and settings, shared by the three formulations.

#include <optional>
#include <string>

#include "core/model/scenario.h"
#include "core/solver/sliding_solver.h"

namespace slidelab {

SlidingProblem NativeProblem(const Scenario& scenario);
// The problem with the whole body lumped into a rigid block of the total mass.
SlidingProblem RigidProblem(const Scenario& scenario);
SolverSettings NativeSettings(const Scenario& scenario, const BodyModel& body);
// Why decoupled or coupled cannot run a scenario (the slammer scheme: a modal body, one way).
std::optional<std::string> FlexibleFormulationCannotRun(const std::string& engine, const Scenario& scenario);
// What every native result records of how it ran.
nlohmann::ordered_json NativeInfo(const std::string& formulation, const SolverSettings& settings, const SolverStats& stats);

// Copies `rigid`, a result laid out for no plates (the rigid-block problem), into the layout of
// `target` (as many plates as its channels hold): every plate's acceleration is the base's (a rigid
// body moves as one), every plate's displacement relative to the base is zero, and the events, the
// values between rows and the peaks method are copied.
void ExpandRigidPlates(const Result& rigid, Result* target);

}  // namespace slidelab
