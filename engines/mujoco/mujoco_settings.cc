#include "engines/mujoco/mujoco_settings.h"

#include <cmath>

namespace slidelab {

namespace {
const char* const kSection = "engines.mujoco";
}

SectionSpec MujocoSection() {
  SectionSpec spec;
  spec.path = kSection;
  spec.doc = "MuJoCo 2.2 (double precision) generalized coordinates on a driven table joint, soft contact, dry friction";
  spec.options = {
      {"step", 1e-4, "s, fixed engine step (one mj_step each, Euler integrator); must divide simulation.output_dt",
       {}, 1e-6, 1e-2},
      {"solver", std::string("newton"), "constraint solver (mjOption.solver): newton, cg or pgs",
       {"newton", "cg", "pgs"}, std::nullopt, std::nullopt},
      {"iterations", 100.0, "main constraint solver iterations per step", {}, 1.0, 10000.0},
      {"tolerance", 1e-14, "main solver tolerance (1, relative improvement of its cost at which it stops). "
                           "Measured: at 1e-10 Newton stopped short at a stick-to-slip switch, its friction and "
                           "accelerations then disagreeing by 0.032 N (2e-4 of the force)", {}, 0.0, 1e-3},
      {"noslip_iterations", 0.0, "iterations of MuJoCo's noslip post-solver (0: off). Measured on the base's dry "
                                 "friction: off, a block below its yield does not move (1e-21 m in 5 s); 10 "
                                 "iterations make it creep (6.8e-9 m, and 6.8e-6 m at friction_impedance 0.9)",
       {}, 0.0, 10000.0},
      {"contact_timeconst", 2e-3, "s, time constant of the contact's normal spring (solref); at least twice the "
                                  "step, the normal force settles within a few of it", {}, 1e-5, 1.0},
      {"friction_timeconst", 2e-4, "s, time constant of the base's dry friction (solreffriction): how fast the "
                                   "soft friction follows the force the base needs to stick", {}, 1e-6, 1.0},
      {"friction_impedance", 0.9999, "1, impedance of the base's dry friction (solimpfriction, its dmin = dmax): "
                                     "nearer 1 the friction is harder and a sticking base creeps less (MuJoCo's "
                                     "largest is 0.9999; at 0.9 the fixed study's weld gave 1.8e-6 m, at 0.9999 "
                                     "1.8e-9 m)", {}, 0.0001, 0.9999},
      {"base_rotation", std::string("fixed"),
       "fixed: the base slides without rocking, as in the native formulation; free is refused (a rocking base "
       "needs MuJoCo's frictional contact, which lifts a sliding base)", {"fixed", "free"}, std::nullopt,
       std::nullopt},
  };
  return spec;
}

MujocoSettings ReadMujocoSettings(const Scenario& scenario) {
  const SectionSpec spec = MujocoSection();
  MujocoSettings settings;
  settings.step = SectionNumber(scenario, spec, "step");
  settings.solver = SectionText(scenario, spec, "solver");
  settings.iterations = static_cast<int>(std::lround(SectionNumber(scenario, spec, "iterations")));
  settings.tolerance = SectionNumber(scenario, spec, "tolerance");
  settings.noslip_iterations = static_cast<int>(std::lround(SectionNumber(scenario, spec, "noslip_iterations")));
  settings.contact_timeconst = SectionNumber(scenario, spec, "contact_timeconst");
  settings.friction_timeconst = SectionNumber(scenario, spec, "friction_timeconst");
  settings.friction_impedance = SectionNumber(scenario, spec, "friction_impedance");
  settings.base_rotation_free = SectionText(scenario, spec, "base_rotation") == "free";
  return settings;
}

nlohmann::ordered_json MujocoSettingsJson(const MujocoSettings& settings) {
  nlohmann::ordered_json json;
  json["step_s"] = settings.step;
  json["solver"] = settings.solver;
  json["iterations"] = settings.iterations;
  json["tolerance"] = settings.tolerance;
  json["noslip_iterations"] = settings.noslip_iterations;
  json["contact_timeconst_s"] = settings.contact_timeconst;
  json["friction_timeconst_s"] = settings.friction_timeconst;
  json["friction_impedance"] = settings.friction_impedance;
  return json;
}

}  // namespace slidelab
