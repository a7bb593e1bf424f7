#include "bare_loop.h"

#include <stdexcept>

#include "core/model/table_motion.h"

namespace slidelab {

BareInput MakeBareInput(const Scenario& scenario, double step, const std::string& step_key) {
  BareInput input;
  input.plan = BuildPhysicsPlan(scenario, step, step_key);
  // The stick/slip emulation changes nothing only with one coefficient, and every loop steps a free base.
  if (input.plan.fixed_base || input.plan.static_friction != input.plan.kinetic_friction) {
    throw std::invalid_argument("the bare loops take a free base with mu_s = mu_k");
  }
  const TableMotion table = TableMotion::FromExcitation(scenario.excitation);
  input.table_pos.resize(static_cast<std::size_t>(input.plan.steps + 2));
  for (std::size_t k = 0; k < input.table_pos.size(); ++k) {
    input.table_pos[k] = table.displacement(static_cast<double>(k) * input.plan.step);
  }
  return input;
}

}  // namespace slidelab
