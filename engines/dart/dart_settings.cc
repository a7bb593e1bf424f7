#include "engines/dart/dart_settings.h"

#include <cmath>

namespace slidelab {

namespace {
const char* const kSection = "engines.dart";
}

SectionSpec DartSection() {
  SectionSpec spec;
  spec.path = kSection;
  spec.doc = "DART 6.12 skeletons (generalized coordinates) on a velocity-driven table joint, boxed-LCP contact";
  spec.options = {
      // 2e-4 s, not the other engines' 1e-4: a DART step costs 3 to 4 times ode's, and at 1e-4 s dart ran
      // the study only 4 to 5 times faster than real time; at 2e-4 s it stays within the agreement
      // suite's bounds (docs/engines.md, dart: Cost).
      {"step", 2e-4, "s, fixed engine step (one World::step each, semi-implicit Euler); must divide "
                     "simulation.output_dt", {}, 1e-6, 1e-2},
      {"lcp_solver", std::string("dantzig"),
       "boxed LCP solver of the contact: dantzig (pivoting, solves the step's LCP exactly) or pgs "
       "(projected Gauss-Seidel, pgs_iterations sweeps); no fallback from one to the other",
       {"dantzig", "pgs"}, std::nullopt, std::nullopt},
      {"pgs_iterations", 100.0, "sweeps per step of the pgs solver (unused by dantzig)", {}, 1.0, 100000.0},
      {"collision", std::string("dart"),
       "collision detector: dart (DART's own box-box) or fcl; never Bullet's (Debian's dart-collision-bullet "
       "is single precision and would clash with the bullet engine's double-precision Bullet)",
       {"dart", "fcl"}, std::nullopt, std::nullopt},
      {"cfm", 1e-9, "1, constraint force mixing of the contact rows (DART scales each row's diagonal by 1 + "
                    "cfm; DART's own default 1e-5 lets a sticking base creep by that fraction of its "
                    "velocity change each step)", {}, 0.0, 1e-2},
      {"erp", 0.01, "1, error reduction parameter of the contact (the fraction of the penetration beyond "
                    "penetration_allowance corrected per step)", {}, 0.0, 1.0},
      {"penetration_allowance", 1e-6, "m, penetration the contact leaves uncorrected, so that the base rests "
                                      "at a small depth instead of being pushed out to zero depth and "
                                      "losing the contact", {}, 0.0, 1e-3},
      {"base_rotation", std::string("fixed"),
       "fixed: the base slides without rocking, as in the native formulation; free is refused (the dart "
       "adapter models the rotation-free base only)", {"fixed", "free"}, std::nullopt, std::nullopt},
  };
  return spec;
}

DartSettings ReadDartSettings(const Scenario& scenario) {
  const SectionSpec spec = DartSection();
  DartSettings settings;
  settings.step = SectionNumber(scenario, spec, "step");
  settings.lcp_solver = SectionText(scenario, spec, "lcp_solver");
  settings.pgs_iterations = static_cast<int>(std::lround(SectionNumber(scenario, spec, "pgs_iterations")));
  settings.collision = SectionText(scenario, spec, "collision");
  settings.cfm = SectionNumber(scenario, spec, "cfm");
  settings.erp = SectionNumber(scenario, spec, "erp");
  settings.penetration_allowance = SectionNumber(scenario, spec, "penetration_allowance");
  settings.base_rotation_free = SectionText(scenario, spec, "base_rotation") == "free";
  return settings;
}

nlohmann::ordered_json DartSettingsJson(const DartSettings& settings) {
  nlohmann::ordered_json json;
  json["step_s"] = settings.step;
  json["lcp_solver"] = settings.lcp_solver;
  json["pgs_iterations"] = settings.pgs_iterations;
  json["collision"] = settings.collision;
  json["cfm"] = settings.cfm;
  json["erp"] = settings.erp;
  json["penetration_allowance_m"] = settings.penetration_allowance;
  return json;
}

}  // namespace slidelab
