#pragma once
// The decoupled and coupled formulations with simulation.scheme: slammer, for the modal body:
// SLAMMER's Newmark-beta steps at the record's own dt (core/slammer/flexible_schemes.h), as a full Result
// (rows at every record sample).

#include <optional>
#include <span>
#include <string>

#include "core/model/result.h"
#include "core/model/scenario.h"
#include "core/slammer/flexible_schemes.h"

namespace slidelab {

// Why the slammer scheme cannot run `formulation` ("decoupled" or "coupled") for this scenario.
std::optional<std::string> SlammerFlexibleCannotRun(const std::string& formulation, const Scenario& scenario);
// Runs SLAMMER's decoupled or coupled scheme; the scenario must have passed SlammerFlexibleCannotRun.
Result SlammerFlexible(const std::string& formulation, const Scenario& scenario);

// SLAMMER's inputs for the scenario's slope (its mode, damping and yield) under the table
// acceleration `table_acceleration` (a_g, m/s^2, scale applied) at `dt`: what SlammerFlexible runs.
SlammerFlexibleInput SlammerFlexibleInputFor(const Scenario& scenario, std::span<const double> table_acceleration,
                                             double dt);

// What a batch needs of SlammerFlexible's Result, from the scheme alone (no rows, no energies):
// the same numbers, as its Summary gives them (SLAMMER's |s|).
struct SlammerFlexibleSummary {
  double permanent = 0.0;  // m, |s| at the end
  double max_abs = 0.0;    // m, max |s| over the samples
  bool ended_sticking = true;
};
SlammerFlexibleSummary SummarizeSlammerFlexible(const std::string& formulation, const Scenario& scenario);

}  // namespace slidelab
