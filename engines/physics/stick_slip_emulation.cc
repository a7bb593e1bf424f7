#include "engines/physics/stick_slip_emulation.h"

#include <cmath>

namespace slidelab {

namespace {
// Relative margin under mu_s N at which the engine's friction counts as saturated: its solvers clamp
// the friction impulse at exactly mu N, so only rounding separates a saturated contact from the bound.
constexpr double kSaturationMargin = 1e-6;
}  // namespace

StickSlipEmulation::StickSlipEmulation(double static_coefficient, double kinetic_coefficient)
    : static_coefficient_(static_coefficient), kinetic_coefficient_(kinetic_coefficient) {}

std::optional<Event> StickSlipEmulation::Update(double time, double friction_force, double normal_force,
                                                double sliding_vel) {
  if (sticking_) {
    const bool saturated = std::abs(friction_force) >= (1.0 - kSaturationMargin) * static_coefficient_ * normal_force;
    // Moving against the friction: the friction opposes the sliding velocity.
    const bool moving = sliding_vel * friction_force < 0.0;
    if (!(saturated && moving)) return std::nullopt;
    sticking_ = false;
    direction_ = sliding_vel > 0.0 ? 1 : -1;
    return Event{time, EventKind::kSlipStart, direction_};
  }
  if (sliding_vel * direction_ > 0.0) return std::nullopt;
  sticking_ = true;
  const int ended = direction_;
  direction_ = 0;
  return Event{time, EventKind::kSlipEnd, ended};
}

}  // namespace slidelab
