#pragma once
// The dart engine's settings: the scenario section engines.dart, its defaults and rules.

#include <string>

#include <nlohmann/json.hpp>

#include "core/model/scenario.h"
#include "core/model/scenario_sections.h"

namespace slidelab {

struct DartSettings {
  double step = 1e-4;                  // s, one World::step each
  std::string lcp_solver = "dantzig";  // dantzig (pivoting, exact) or pgs (projected Gauss-Seidel)
  int pgs_iterations = 100;            // PGS sweeps per step (lcp_solver pgs)
  std::string collision = "dart";      // dart (DART's own box-box) or fcl
  double cfm = 1e-9;                   // 1, ContactConstraint's constraint force mixing (relative)
  double erp = 0.01;                   // 1, ContactConstraint's error reduction parameter
  double penetration_allowance = 1e-6; // m, depth the contact leaves uncorrected (ContactConstraint error allowance)
  bool base_rotation_free = false;     // asked for a rocking base: refused (DartEngine::AdapterCannotRun)
};

SectionSpec DartSection();
DartSettings ReadDartSettings(const Scenario& scenario);
nlohmann::ordered_json DartSettingsJson(const DartSettings& settings);

}  // namespace slidelab
