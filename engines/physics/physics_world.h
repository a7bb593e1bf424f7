#pragma once
// What an adapter gives the engine-neutral driver: a world built from a PhysicsPlan that advances one
// fixed step at a time and reports the state in the plan's frame (x along the plane, SI units).
// Nothing here knows Bullet or ODE; each adapter implements it in its own folder.

#include <Eigen/Dense>

#include <limits>

namespace slidelab {

// What the driver prescribes for one step.
struct StepCommand {
  double table_disp_next = 0.0;       // m, the table's position at the end of the step
  double table_vel = 0.0;             // m/s, the table's velocity over the step (carries it there)
  double friction_coefficient = 0.0;  // the one coefficient the engine uses for the base-table contact
  Eigen::VectorXd plate_force;        // N, along x on each plate (the opposite force acts on the base)
};

// The body's state at the end of a step, and the interface forces over that step.
struct WorldState {
  double base_pos = 0.0;            // m, absolute position of the base along x (its start is the table's)
  double base_vel = 0.0;            // m/s, absolute
  Eigen::VectorXd plate_disp;       // m, plates relative to the base along x
  Eigen::VectorXd plate_vel;        // m/s, relative to the base
  double interface_force = 0.0;     // N, along x, of the table on the base (contact impulses / step,
                                    // plus the weld's force in the fixed condition)
  double normal_force = 0.0;        // N, of the table on the base, normal to the plane
  bool in_contact = true;           // the base touches the table
};

class PhysicsWorld {
 public:
  virtual ~PhysicsWorld() = default;
  // The state at t = 0 (forces zero).
  virtual WorldState Initial() const = 0;
  virtual WorldState Step(const StepCommand& command) = 0;
  // m/s, the speed at which the engine clamps a joint's velocity (Bullet's btMultiBody: 100 m/s), or
  // infinity when it has none: a velocity held there is the clamp's, not the body's.
  virtual double velocity_clamp() const { return std::numeric_limits<double>::infinity(); }
};

}  // namespace slidelab
