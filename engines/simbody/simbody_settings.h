#pragma once
// The simbody engine's settings: the scenario section engines.simbody, its defaults and rules.

#include <nlohmann/json.hpp>

#include "core/model/scenario.h"
#include "core/model/scenario_sections.h"

namespace slidelab {

struct SimbodySettings {
  double step = 1e-4;               // s, one semi-explicit Euler step of the multibody tree each
  bool realize_each_step = false;   // dynamics "realize": Simbody realizes the state every step (else its M^-1 operator)
  bool base_rotation_free = false;  // asked for a rocking base: refused (SimbodyEngine::AdapterCannotRun)
};

SectionSpec SimbodySection();
SimbodySettings ReadSimbodySettings(const Scenario& scenario);
nlohmann::ordered_json SimbodySettingsJson(const SimbodySettings& settings);

}  // namespace slidelab
