#pragma once
// What makes a physics engine's result not the model's, checked by the driver after every step
// (limits in core/model/run_limits.h): the base off the table or lifted (normal force gone), the
// energy balance's residual beyond its bound, a velocity held at the engine's clamp, a welded base
// moving on the table. Each throws RunError (exit 4) naming the time and the check. And, before the
// run, whether the step is too coarse for the body's highest mode (a warning, not a refusal).

#include <string>

#include "core/model/scenario.h"
#include "engines/physics/physics_plan.h"
#include "engines/physics/physics_world.h"

namespace slidelab {

class PhysicsValidity {
 public:
  // `velocity_clamp` is the world's (m/s, infinity for none); the starts are the table's and the base's
  // positions at t = 0 (m).
  PhysicsValidity(const PhysicsPlan& plan, double velocity_clamp, double table_start, double base_start);

  // After the step that ended at `t` (s) in `state`, the table at `table_disp` (m), with the energy
  // residual and its scale (J) at that state.
  void Check(double t, const WorldState& state, double table_disp, double residual, double scale);

 private:
  const PhysicsPlan& plan_;
  double clamp_, table_start_, base_start_;
  long lifted_steps_ = 0;
};

// "" when the engine step gives at least kPhysicsMinStepsPerPeriod steps per period of the body's
// highest mode; else the warning, naming the step's key, the mode and the numbers.
std::string CoarseStepWarning(const Scenario& scenario, const PhysicsPlan& plan, const std::string& step_key);

}  // namespace slidelab
