#pragma once
// Turns a physics engine's step states into the standard channels (core/model/result.h) with the native
// solver's definitions (docs/physics.md: energy): accelerations by differencing the engine's velocities over
// one step, interface forces from the engine's contact impulses over the step, and each energy term
// integrated step by step from the same quantities, so the residual measures the engine's own balance.

#include "core/model/result.h"
#include "core/model/table_motion.h"
#include "engines/physics/physics_plan.h"
#include "engines/physics/physics_world.h"

namespace slidelab {

class ChannelRecorder {
 public:
  ChannelRecorder(const PhysicsPlan& plan, const TableMotion& table, Result* result);

  // Step k took the body from `before` (at time t = k h) to `after` under `command`; `sticking` is the
  // interface state at t. Accumulates the energy integrals and appends the row of time t when k is a
  // multiple of the output stride or the last step (a row needs the step after it, for the accelerations
  // and forces).
  void RecordStep(long k, const WorldState& before, const WorldState& after, const StepCommand& command,
                  double table_vel_before, bool sticking);

  // After RecordStep(k, before, after, ...): the energy balance's residual at `after` (J, the native
  // definition: input + gravity - kinetic and strain gained - damping - friction), and its scale (J,
  // the largest |input| so far plus |friction|, |damping| and |gravity| now, as the summary's plus
  // gravity's work on a slope).
  double EnergyResidual(const WorldState& after) const;
  double EnergyScale() const;

 private:
  void AppendRow(double t, const WorldState& before, const WorldState& after, double table_vel_before,
                 bool sticking);

  const PhysicsPlan& plan_;
  const TableMotion& table_;
  Result* result_;
  ChannelLayout layout_;
  Eigen::VectorXd masses_;
  double table_start_ = 0.0, base_start_ = 0.0;
  double energy_input_ = 0.0, energy_damping_ = 0.0, energy_friction_ = 0.0, energy_gravity_ = 0.0;
  double initial_kinetic_ = 0.0, initial_strain_ = 0.0;
  double max_abs_input_ = 0.0;
  std::vector<double> row_;
  // Per-plate scratch, sized once: a step allocates nothing (the products are evaluated as before, into
  // these instead of temporaries, so the figures are the same to the bit).
  Eigen::VectorXd mean_vel_, viscous_;
  mutable Eigen::VectorXd elastic_;
};

}  // namespace slidelab
