#pragma once
// Where a phase of the native solver ends: the first time inside a step at which a stick's
// required friction exceeds what friction can hold, or a slip's sliding velocity returns to zero,
// located on the phase's exact solution to within the event time tolerance.

#include <limits>
#include <span>

#include "core/solver/phase_dynamics.h"

namespace slidelab {

class SwitchLocator {
 public:
  // What FindSwitch and the searches return when the phase does not end in the step. (A plain
  // double, not std::optional<double>: GCC builds the optional in memory with a byte store and
  // reads it back as a word, a failed store forwarding that cost about 3 % of the coupled study.)
  static constexpr double kNoSwitch = -std::numeric_limits<double>::infinity();

  // holding_force: N, mu_s N, the most friction that can hold the base.
  SwitchLocator(PhaseDynamics* phases, const SlidingProblem& problem, double holding_force,
                double event_time_tolerance, SolverStats* stats);

  // The first time in (from.t, to.t] where the current phase ends, or kNoSwitch; `to` is the
  // phase's solution at the end of the step from `from`.
  double FindSwitch(PhaseState* from, PhaseState* to);

 private:
  // The switch functions of the current phase, each a branch: +1 / -1 in stick, d F_req - mu_s N
  // (slip when > 0, in direction -d); 0 in slip, direction s' (the slip ends when <= 0).
  std::span<const int> Branches() const;
  double SwitchFunction(PhaseState* state, int branch, double* rate);
  static bool IsAfter(int branch, double value) { return branch == 0 ? value <= 0.0 : value > 0.0; }
  // A time in (from.t, to.t] known to be past the switch of `branch`, or kNoSwitch when the branch
  // does not switch in the step.
  double PastSwitch(PhaseState* from, PhaseState* to, int branch);
  // Both ends before the switch: whether the function crosses and comes back inside the step,
  // judged from the cubic through its values and slopes and probed on the exact solution.
  double CrossingInside(PhaseState* from, double h, int branch, double value_from, double rate_from,
                                       double value_to, double rate_to);
  // The switch between lo (before) and hi (after), by safeguarded Newton keeping the bracket.
  double Locate(PhaseState* from, double lo, double hi, int branch);

  PhaseDynamics* phases_;
  bool fixed_base_, downslope_only_;
  double holding_force_;         // N
  double event_time_tolerance_;  // s
  SolverStats* stats_;
  PhaseState probe_;
};

}  // namespace slidelab
