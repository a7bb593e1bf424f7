#pragma once
// The mujoco engine's settings: the scenario section engines.mujoco, its defaults and rules.

#include <string>

#include <nlohmann/json.hpp>

#include "core/model/scenario.h"
#include "core/model/scenario_sections.h"

namespace slidelab {

struct MujocoSettings {
  double step = 1e-4;               // s, one mj_step per step
  std::string solver = "newton";    // newton, cg or pgs (mjOption.solver)
  int iterations = 100;             // main solver iterations per step
  double tolerance = 1e-14;         // main solver tolerance (relative cost improvement)
  int noslip_iterations = 0;        // noslip post-solver iterations (measured: they make the dry friction creep)
  double contact_timeconst = 2e-3;  // s, the contact's solref time constant (its stiffness)
  double friction_timeconst = 2e-4; // s, the dry friction's solreffriction time constant
  double friction_impedance = 0.9999;  // 1, the dry friction's solimpfriction impedance (dmin = dmax)
  bool base_rotation_free = false;  // asked for a rocking base: refused (MujocoEngine::AdapterCannotRun)
};

SectionSpec MujocoSection();
MujocoSettings ReadMujocoSettings(const Scenario& scenario);
nlohmann::ordered_json MujocoSettingsJson(const MujocoSettings& settings);

}  // namespace slidelab
