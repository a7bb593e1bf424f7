#include "engines/physics/physics_plan.h"

#include <cmath>
#include <sstream>

#include "core/model/body_model.h"
#include "core/base/error.h"

namespace slidelab {

namespace {

// A table much larger than any sliding or table stroke, so the base never reaches its edge.
constexpr double kTableHalfLength = 50.0;  // m
constexpr double kTableThickness = 0.1;    // m

int OutputStride(const Scenario& scenario, double step, const std::string& step_key) {
  if (auto rule = StepDoesNotDivideOutput(scenario, step)) {
    std::ostringstream message;
    message << scenario.source_file << ": " << step_key << " (" << step << " s) " << *rule;
    throw InputError(message.str());
  }
  return static_cast<int>(std::round(scenario.simulation.output_dt / step));
}

}  // namespace

std::optional<std::string> StepDoesNotDivideOutput(const Scenario& scenario, double step) {
  const double ratio = scenario.simulation.output_dt / step;
  const double whole = std::round(ratio);
  if (whole >= 1.0 && std::abs(ratio - whole) <= 1e-9 * whole) return std::nullopt;
  std::ostringstream rule;
  rule << "must divide simulation.output_dt (" << scenario.simulation.output_dt
       << " s) into a whole number of engine steps";
  return rule.str();
}

PhysicsPlan BuildPhysicsPlan(const Scenario& scenario, double step, const std::string& step_key) {
  PhysicsPlan plan;
  const BodyModel body = BuildBodyModel(scenario.body);
  plan.base_mass = body.base_mass;
  plan.base_size = scenario.body.base.size;
  for (const Plate& plate : scenario.body.plates) {
    if (scenario.body.kind != BodyKind::kLumped) break;
    plan.plates.push_back({plate.mass, plate.radius, plate.thickness, plate.height});
  }
  plan.stiffness = body.stiffness;
  plan.damping = body.damping;
  plan.heights = body.heights;
  plan.rod_stress_per_moment = body.rod_stress_per_moment;

  const double theta = scenario.incline_rad();
  plan.gravity = {kStandardGravity * std::sin(theta), 0.0, -kStandardGravity * std::cos(theta)};
  plan.gravity_along = scenario.gravity_along_plane();
  plan.normal_force = scenario.normal_force();
  plan.total_mass = scenario.total_mass();
  const int n = body.size();
  plan.initial_plate_disp = n > 0 ? Eigen::VectorXd(body.stiffness.ldlt().solve(body.node_mass * plan.gravity_along))
                                  : Eigen::VectorXd();

  const double width = std::max(scenario.body.base.size[1], 1.0);
  plan.table_size = {2.0 * kTableHalfLength, 4.0 * width, kTableThickness};

  plan.fixed_base = scenario.interface.condition == InterfaceCondition::kFixed;
  plan.static_friction = scenario.interface.friction.static_coefficient;
  plan.kinetic_friction = scenario.interface.friction.kinetic_coefficient;

  plan.step = step;
  plan.output_stride = OutputStride(scenario, step, step_key);
  plan.end_time = scenario.excitation.end_time();
  const double steps = std::floor(plan.end_time / step + 1e-9);
  if (!(steps <= scenario.limits.max_steps)) {
    std::ostringstream message;
    message << scenario.source_file << ": " << step_key << " (" << step << " s) gives " << steps << " steps over the "
            << plan.end_time << " s of motion and tail; at most " << scenario.limits.max_steps
            << " (limits.max_steps raises it)";
    throw InputError(message.str());
  }
  plan.steps = static_cast<long>(steps);
  return plan;
}

}  // namespace slidelab
