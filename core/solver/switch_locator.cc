#include "core/solver/switch_locator.h"

#include <algorithm>
#include <cmath>

namespace slidelab {

namespace {

// Newton iterations of one location; the bracket halves at least every other one, so 200 is far
// beyond what a 1e-12 s tolerance on a step of milliseconds needs.
constexpr int kMaxLocateIterations = 200;

// s: a slip starts with s' = 0, so right after its start the switch function is zero to rounding;
// no probe this close to the step's start.
constexpr double kNoProbeAfterStart = 1e-9;

}  // namespace

SwitchLocator::SwitchLocator(PhaseDynamics* phases, const SlidingProblem& problem, double holding_force,
                             double event_time_tolerance, SolverStats* stats)
    : phases_(phases),
      fixed_base_(problem.fixed_base),
      downslope_only_(problem.downslope_only),
      holding_force_(holding_force),
      event_time_tolerance_(event_time_tolerance),
      stats_(stats) {}

std::span<const int> SwitchLocator::Branches() const {
  static constexpr int kSlipBranches[] = {0};
  static constexpr int kDownslopeBranches[] = {-1};
  static constexpr int kTwoWayBranches[] = {+1, -1};
  if (phases_->phase() == Phase::kSlip) return kSlipBranches;
  if (downslope_only_) return kDownslopeBranches;
  return kTwoWayBranches;
}

double SwitchLocator::SwitchFunction(PhaseState* state, int branch, double* rate) {
  if (branch == 0) {
    *rate = phases_->direction() * phases_->SlidingAcceleration(state);
    return phases_->direction() * state->sv;
  }
  *rate = branch * phases_->RequiredFrictionRate(state);
  return branch * phases_->RequiredFriction(state) - holding_force_;
}

double SwitchLocator::FindSwitch(PhaseState* from, PhaseState* to) {
  if (fixed_base_) return kNoSwitch;
  double earliest = kNoSwitch;
  for (int branch : Branches()) {
    const double hi = PastSwitch(from, to, branch);
    if (hi == kNoSwitch) continue;
    const double time = Locate(from, from->t, hi, branch);
    if (earliest == kNoSwitch || time < earliest) earliest = time;
  }
  return earliest;
}

double SwitchLocator::PastSwitch(PhaseState* from, PhaseState* to, int branch) {
  double rate_from = 0.0, rate_to = 0.0;
  const double value_from = SwitchFunction(from, branch, &rate_from);
  const double value_to = SwitchFunction(to, branch, &rate_to);
  if (IsAfter(branch, value_to)) return to->t;
  return CrossingInside(from, to->t - from->t, branch, value_from, rate_from, value_to, rate_to);
}

double SwitchLocator::CrossingInside(PhaseState* from, double h, int branch, double value_from,
                                                    double rate_from, double value_to, double rate_to) {
  const double a = value_from, b = rate_from * h, c = value_to, d = rate_to * h;
  // p(x) = a + b x + (3(c-a) - 2b - d) x^2 + (2(a-c) + b + d) x^3, x in [0, 1].
  const double q2 = 3 * (c - a) - 2 * b - d, q3 = 2 * (a - c) + b + d;
  const double disc = q2 * q2 - 3 * q3 * b;
  if (disc < 0) return kNoSwitch;
  for (double sign : {-1.0, 1.0}) {
    const double x = q3 != 0 ? (-q2 + sign * std::sqrt(disc)) / (3 * q3) : (q2 != 0 ? -b / (2 * q2) : -1);
    if (x <= 0.0 || x >= 1.0 || x * h < kNoProbeAfterStart) continue;
    // An extremum that stays clearly before the switch needs no probe.
    const double p = a + x * (b + x * (q2 + x * q3));
    if (!IsAfter(branch, p) && std::abs(p) > 1e-3 * (std::abs(a) + std::abs(c))) continue;
    phases_->Propagate(from, from->t + x * h, &probe_);
    double rate = 0.0;
    if (IsAfter(branch, SwitchFunction(&probe_, branch, &rate))) return probe_.t;
  }
  return kNoSwitch;
}

double SwitchLocator::Locate(PhaseState* from, double lo, double hi, int branch) {
  // Safeguarded Newton on the exact solution, keeping the bracket: f(lo) "before", f(hi) "after".
  double t = hi;
  for (int iteration = 0; iteration < kMaxLocateIterations; ++iteration) {
    ++stats_->event_iterations;
    phases_->Propagate(from, t, &probe_);
    double rate = 0.0;
    const double value = SwitchFunction(&probe_, branch, &rate);
    const bool after = IsAfter(branch, value);
    if (after) hi = t;
    else lo = t;
    if (hi - lo <= event_time_tolerance_) break;
    double next = rate != 0.0 ? t - value / rate : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    // Newton that barely moves the far end: step just across so the bracket shrinks.
    if (std::abs(next - t) < 0.25 * event_time_tolerance_) {
      next = after ? t - 0.5 * event_time_tolerance_ : t + 0.5 * event_time_tolerance_;
    }
    t = std::clamp(next, lo, hi);
  }
  return hi;  // the first time known to be past the switch
}

}  // namespace slidelab
