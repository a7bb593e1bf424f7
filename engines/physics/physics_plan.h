#pragma once
// The scenario as a physics engine's bodies, engine-neutral (no Bullet or ODE types): a kinematic
// table, a base box resting on it, plates on x-sliders above the base, and the body's K and C that the
// driver applies explicitly as slider forces each step. Every adapter translates this one plan into its
// own bodies, joints and contacts, so both engines model exactly the same thing.
//
// Frame: x along the sliding plane (downslope positive), y across, z normal to the plane. On an incline
// the plane stays horizontal in the engine and gravity is tilted instead: (g sin(theta), 0, -g cos(theta)).

#include <Eigen/Dense>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/model/scenario.h"

namespace slidelab {

struct PlanPlate {
  double mass = 0.0;       // kg
  double radius = 0.0;     // m
  double thickness = 0.0;  // m
  double height = 0.0;     // m, plate centre above the top of the base
};

struct PhysicsPlan {
  // Table: a box whose top face is the plane z = 0, kinematic, moving along x.
  std::array<double, 3> table_size{0, 0, 0};  // m, full size along x, y, z
  // Base: a box of the base's size and mass, its bottom face resting on the table at z = 0.
  double base_mass = 0.0;                    // kg
  std::array<double, 3> base_size{0, 0, 0};  // m, full size along x, y, z
  std::vector<PlanPlate> plates;             // bottom to top
  Eigen::MatrixXd stiffness;                 // N/m, body with the base held fixed
  Eigen::MatrixXd damping;                   // N s/m
  Eigen::VectorXd heights;                   // m, plate centres above the base top
  double rod_stress_per_moment = 0.0;        // Pa per N m
  Eigen::VectorXd initial_plate_disp;        // m, static equilibrium under gravity along the plane

  std::array<double, 3> gravity{0, 0, 0};    // m/s^2, in the engine frame
  double gravity_along = 0.0;                // m/s^2, g sin(theta)
  double normal_force = 0.0;                 // N, M_t g cos(theta) (what the contact should carry)
  double total_mass = 0.0;                   // kg

  bool fixed_base = false;         // the base welded to the table
  double static_friction = 0.0;    // mu_s
  double kinetic_friction = 0.0;   // mu_k

  double step = 1e-4;          // s, the engine's fixed step
  long steps = 0;              // engine steps to the end time
  int output_stride = 10;      // engine steps per output row
  double end_time = 0.0;       // s
};

// nullopt when `step` (s) divides simulation.output_dt into a whole number of engine steps; otherwise
// the rule it breaks.
std::optional<std::string> StepDoesNotDivideOutput(const Scenario& scenario, double step);

// Builds the plan for `scenario` with engine step `step` (s). `step_key` names the setting in messages.
// Throws InputError when the step does not divide simulation.output_dt into a whole number of steps.
PhysicsPlan BuildPhysicsPlan(const Scenario& scenario, double step, const std::string& step_key);

}  // namespace slidelab
