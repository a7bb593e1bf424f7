#pragma once
// Static and kinetic friction (mu_s > mu_k) from an engine that has one friction coefficient per
// contact (DESIGN.md: stick, slip). The engine is given mu_s while the base sticks; once the friction it
// produced is saturated at mu_s N and the base moves relative to the table against it, the coefficient
// drops to mu_k; when the sliding velocity crosses zero the coefficient returns to mu_s and the engine's
// own contact makes the stick test again. The switch back is a sign change of the sliding velocity, not
// a velocity threshold (a threshold delays it and lengthens every slip).

#include <optional>

#include "core/result.h"

namespace slidelab {

class StickSlipEmulation {
 public:
  StickSlipEmulation(double static_coefficient, double kinetic_coefficient);

  // The coefficient to give the engine for the next step.
  double coefficient() const { return sticking_ ? static_coefficient_ : kinetic_coefficient_; }
  bool sticking() const { return sticking_; }
  int direction() const { return direction_; }

  // After a step that ended at `time` (s): the interface force along the plane the step produced
  // (N, table on base), the normal force it produced (N), and the sliding velocity at its end (m/s).
  // Returns the event when the state changed.
  std::optional<Event> Update(double time, double friction_force, double normal_force, double sliding_vel);

 private:
  double static_coefficient_;
  double kinetic_coefficient_;
  bool sticking_ = true;
  int direction_ = 0;  // sign of the sliding velocity of the current slip
};

}  // namespace slidelab
