#include "engines/physics/stick_slip_emulation.h"

#include <cmath>

namespace slidelab {

namespace {
// Relative margin under mu_s N at which the engine's friction counts as saturated. An iterative solver
// clamps each friction row at mu times the normal impulse of its own iteration, and the normal impulse
// still moves in later iterations: Bullet's 50 iterations leave a sliding contact at 0.999993 mu N.
// 1e-4 is ten times that shortfall, and the base must also move against the friction to switch.
constexpr double kSaturationMargin = 1e-4;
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
