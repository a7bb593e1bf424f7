#pragma once
// The native stick/slip solver of a base with a linear body on a moving table (docs/physics.md: physics).
// Stick and Coulomb-slip phases are linear with known forcing, so each is solved in closed form
// (LinearResponse) and the switches between them are located as events on that exact solution;
// a velocity-dependent slip is integrated by an embedded Runge-Kutta scheme (SlipIntegrator).
// A body of no plates is the rigid (Newmark) block.

#include <string>

#include "core/base/run_progress.h"
#include "core/model/body_model.h"
#include "core/model/result.h"
#include "core/model/scenario.h"
#include "core/model/table_motion.h"

namespace slidelab {

struct SlidingProblem {
  BodyModel body;               // base mass, plates (possibly none), K, C, rod stress factor
  double gravity_along = 0.0;   // m/s^2, g sin(theta)
  double normal_force = 0.0;    // N
  Friction friction;
  bool fixed_base = false;      // the base never slides
  bool downslope_only = false;  // s' < 0 is forbidden
};

struct SolverSettings {
  double output_dt = 1e-3;   // s, rows of the result
  double end_time = 0.0;     // s
  double tolerance = 1e-9;   // relative and absolute error per step of the Runge-Kutta slip phases
  double max_step = 0.0;     // s, cap on the internal step (0: chosen from the body and the motion)
  double event_time_tolerance = 1e-12;  // s, how closely a switch is located
  RunProgress* progress = nullptr;       // told the time of every output row, when given
  // Rows of the channels only (Simulation::channels_only): no peaks between rows, no energy
  // integrals (the energy columns are 0). The state, the switches and the channels are unchanged.
  bool channels_only = false;
};

struct SolverStats {
  long steps = 0;
  long events = 0;
  long event_iterations = 0;
  long peak_turns = 0;  // turns of the peak channels located inside steps (each one or two propagations)
  double internal_step = 0.0;  // s
};

// Solves and appends the rows (ChannelLayout of the problem's plate count) and events to `result`,
// whose columns must already be laid out for that many plates. `table` must be a TableMotion when
// the body has plates (the closed-form response needs its segments). Throws RunError on a
// non-finite or runaway state.
SolverStats SolveSliding(const SlidingProblem& problem, const Motion& table, const SolverSettings& settings,
                         Result* result);

// Result::peaks_method of a native run (docs/outputs.md: peaks).
inline constexpr const char* kPeaksExact = "exact (between rows)";
inline constexpr const char* kPeaksExactSampledSlip =
    "exact (between rows); velocity-dependent slip phases at the Runge-Kutta steps";

// The internal step cap chosen for a body and an excitation (s).
double AutomaticMaxStep(const BodyModel& body, const Excitation& excitation);

}  // namespace slidelab
