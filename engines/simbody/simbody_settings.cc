#include "engines/simbody/simbody_settings.h"

#include <string>

namespace slidelab {

namespace {
const char* const kSection = "engines.simbody";
}

SectionSpec SimbodySection() {
  SectionSpec spec;
  spec.path = kSection;
  spec.doc = "Simbody 3.7 multibody tree on sliders, the base-table friction a constraint on the base's acceleration, "
             "fixed-step semi-explicit Euler";
  spec.options = {
      {"step", 1e-4, "s, fixed engine step (one solve of Simbody's tree and one semi-explicit Euler step each); "
                     "must divide simulation.output_dt", {}, 1e-6, 1e-2},
      {"dynamics", std::string("operator"),
       "how Simbody gives the tree's accelerations each step: operator applies its M^-1 operator to the plates' "
       "forces on the tree realized at the start (exact here: sliders along one axis have a constant mass matrix); "
       "realize realizes the moving state through Acceleration every step (Simbody's general path: the same "
       "results to rounding, about 6 times the cost)", {"operator", "realize"}, std::nullopt, std::nullopt},
      {"base_rotation", std::string("fixed"),
       "fixed: the base slides without rocking, as in the native formulation; free is refused (the base is a "
       "slider on the plane, with no box contact that could rock)", {"fixed", "free"}, std::nullopt, std::nullopt},
  };
  return spec;
}

SimbodySettings ReadSimbodySettings(const Scenario& scenario) {
  const SectionSpec spec = SimbodySection();
  SimbodySettings settings;
  settings.step = SectionNumber(scenario, spec, "step");
  settings.realize_each_step = SectionText(scenario, spec, "dynamics") == "realize";
  settings.base_rotation_free = SectionText(scenario, spec, "base_rotation") == "free";
  return settings;
}

nlohmann::ordered_json SimbodySettingsJson(const SimbodySettings& settings) {
  nlohmann::ordered_json json;
  json["step_s"] = settings.step;
  json["dynamics"] = settings.realize_each_step ? "realize" : "operator";
  json["integrator"] = "semi-explicit Euler, fixed step";
  return json;
}

}  // namespace slidelab
