#include "engines/physics/physics_validity.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/base/error.h"
#include "core/model/body_model.h"
#include "core/model/run_limits.h"

namespace slidelab {

namespace {

[[noreturn]] void Invalid(double t, const std::string& check) {
  std::ostringstream message;
  message << "physics engine result not valid at t = " << t << " s: " << check;
  throw RunError(message.str());
}

}  // namespace

PhysicsValidity::PhysicsValidity(const PhysicsPlan& plan, double velocity_clamp, double table_start, double base_start)
    : plan_(plan), clamp_(velocity_clamp), table_start_(table_start), base_start_(base_start) {}

void PhysicsValidity::Check(double t, const WorldState& state, double table_disp, double residual, double scale) {
  if (plan_.fixed_base) {
    const double drift = (state.base_pos - base_start_) - (table_disp - table_start_);
    if (std::abs(drift) > kPhysicsMaxWeldDrift) {
      std::ostringstream check;
      check << "the welded base moved " << drift << " m on the table (the weld allows " << kPhysicsMaxWeldDrift << " m)";
      Invalid(t, check.str());
    }
  } else {
    const bool lifted = !state.in_contact || state.normal_force < kPhysicsMinNormalFraction * plan_.normal_force;
    lifted_steps_ = lifted ? lifted_steps_ + 1 : 0;
    if (lifted_steps_ > kPhysicsMaxLiftedSteps) {
      std::ostringstream check;
      check << "the base is off the table or lifted: for " << lifted_steps_ << " steps the table pressed on it with "
            << state.normal_force << " N" << (state.in_contact ? "" : " (no contact)") << ", under "
            << kPhysicsMinNormalFraction << " of the " << plan_.normal_force << " N of its weight";
      Invalid(t, check.str());
    }
  }
  const double held = clamp_ * kPhysicsClampFraction;
  for (int i = 0; i < state.plate_vel.size(); ++i) {
    if (std::abs(state.plate_vel[i]) >= held) {
      std::ostringstream check;
      check << "plate" << i + 1 << "'s velocity " << state.plate_vel[i] << " m/s is at the engine's clamp of " << clamp_
            << " m/s (the clamp's value, not the body's)";
      Invalid(t, check.str());
    }
  }
  if (std::abs(state.base_vel) >= held) {
    std::ostringstream check;
    check << "the base's velocity " << state.base_vel << " m/s is at the engine's clamp of " << clamp_ << " m/s";
    Invalid(t, check.str());
  }
  const double floor = plan_.total_mass * kStandardGravity * kPhysicsResidualFloorDistance;
  if (std::abs(residual) > kPhysicsMaxRelativeResidual * std::max(scale, floor)) {
    std::ostringstream check;
    check << "the energy balance's residual is " << residual << " J, " << std::abs(residual) / std::max(scale, floor)
          << " of its scale of " << std::max(scale, floor) << " J (input, friction, damping and gravity work; at most "
          << kPhysicsMaxRelativeResidual << ")";
    Invalid(t, check.str());
  }
}

std::string CoarseStepWarning(const Scenario& scenario, const PhysicsPlan& plan, const std::string& step_key) {
  if (plan.plates.empty()) return "";
  const BodyModel body = BuildBodyModel(scenario.body);
  const Modes modes = ComputeModes(body.node_mass, body.stiffness);
  const double top_hz = modes.frequency_hz.maxCoeff();
  const double steps_per_period = 1.0 / (top_hz * plan.step);
  if (steps_per_period >= kPhysicsMinStepsPerPeriod) return "";
  std::ostringstream warning;
  warning << step_key << " (" << plan.step << " s) gives " << steps_per_period << " steps per period of the body's highest mode ("
          << top_hz << " Hz), fewer than " << kPhysicsMinStepsPerPeriod
          << ": the explicit rod forces lose accuracy, and below pi steps a period they are unstable; a step of at most "
          << 1.0 / (top_hz * kPhysicsMinStepsPerPeriod) << " s resolves it";
  return warning.str();
}

}  // namespace slidelab
