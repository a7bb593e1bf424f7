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
  // Saturated at the coefficient the engine was given for the step that just ended.
  const bool saturated = std::abs(friction_force) >= (1.0 - kSaturationMargin) * coefficient() * normal_force;
  if (phase_ == Phase::kSticking) {
    // Moving against the friction: the friction opposes the sliding velocity.
    const bool moving = sliding_vel * friction_force < 0.0;
    if (!(saturated && moving)) return std::nullopt;
    phase_ = Phase::kSliding;
    direction_ = sliding_vel > 0.0 ? 1 : -1;
    last_sliding_vel_ = sliding_vel;
    return Event{time, EventKind::kSlipStart, direction_};
  }
  const double previous_vel = last_sliding_vel_;
  last_sliding_vel_ = sliding_vel;
  if (sliding_vel * direction_ > 0.0 && saturated) {
    // Still sliding. Will the velocity, changing as it did over this step, reach zero in the next one?
    const bool stops_in_next_step = (2.0 * sliding_vel - previous_vel) * direction_ <= 0.0;
    phase_ = stops_in_next_step ? Phase::kStopping : Phase::kSliding;
    return std::nullopt;
  }
  // Zero or reversed, or the engine's contact held the base below the friction it was allowed.
  phase_ = Phase::kSticking;
  const int ended = direction_;
  direction_ = 0;
  return Event{time, EventKind::kSlipEnd, ended};
}

}  // namespace slidelab
