#include "engines/ode/ode_engine.h"

#include "engines/ode/factory.h"
#include "engines/ode/ode_config.h"
#include "engines/ode/ode_runtime.h"
#include "engines/ode/ode_settings.h"
#include "engines/ode/ode_world.h"
#include "engines/physics/physics_engine.h"

namespace slidelab {

namespace {

// ODE's part of a run: its settings, its world, what engine_info says of the mapping and the warnings
// ODE reported.
class OdeWorldFactory : public PhysicsWorldFactory {
 public:
  explicit OdeWorldFactory(const Scenario& scenario) : settings_(ReadOdeSettings(scenario)) {}

  double step() const override { return settings_.step; }

  std::unique_ptr<PhysicsWorld> MakeWorld(const PhysicsPlan& plan, double table_start, double table_vel_start) override {
    TakeOdeWarnings();  // only this run's warnings reach its engine_info
    return std::make_unique<OdeWorld>(plan, settings_, table_start, table_vel_start);
  }

  nlohmann::ordered_json Describe(const PhysicsPlan& plan) const override {
    const bool rocking = settings_.base_rotation_free && !plan.fixed_base;
    nlohmann::ordered_json info;
    info["engine"] = "ODE " SLIDELAB_ODE_VERSION ", double precision";
    info["settings"] = OdeSettingsJson(settings_);
    info["mapping"] = rocking ? "base box free to rock (differs from the native model, which has no rocking); "
                                "plates on slider joints along x"
                              : "base box with its rotation held at zero (rotation-free, as the native model); plates "
                                "on slider joints along x";
    if (rocking) {
      info["differs_from_native"] = "engines.ode.base_rotation is free: the base may rock and lift, which the native "
                                    "formulation excludes";
    }
    if (plan.fixed_base) info["fixed_base"] = "the base welded to the table by a fixed joint (no contact)";
    info["table"] = "kinematic body (dBodySetKinematic), set each step to its position with the velocity that "
                    "carries it to the next";
    info["contact"] = std::string("box-box, dContactApprox1 (mu a coefficient of the normal force), friction rows "
                                  "with their own CFM (dContactSlip1/2 = engines.ode.friction_cfm), bounce 0, "
                                  "forces from contact joint feedback") +
                      (rocking ? "" : "; the face's points merged into one contact at their centroid, the base's "
                                      "rotational inertia scaled by 1e6 and its angular speed clamped to 0");
    return info;
  }

  void AddAfterRun(nlohmann::ordered_json* info) override {
    const std::vector<std::string> warnings = TakeOdeWarnings();
    (*info)["warnings"] = warnings;
  }

 private:
  OdeSettings settings_;
};

class OdeEngine : public PhysicsEngine {
 public:
  std::string name() const override { return "ode"; }
  std::string description() const override { return OdeEngineDescription(); }

 protected:
  std::optional<std::string> AdapterCannotRun(const Scenario& scenario) const override {
    if (ReadOdeSettings(scenario).exact_step_with_corners && scenario.interface.condition == InterfaceCondition::kFree) {
      return "engines.ode.stepper world with engines.ode.base_rotation free: dWorldStep's exact LCP cannot hold "
             "the four corner contacts of the base's face (on the free study its friction dropped out at some "
             "of them: 5,435 slip episodes where the native model has 9); use stepper quick (or auto)";
    }
    return std::nullopt;
  }

  std::unique_ptr<PhysicsWorldFactory> MakeWorldFactory(const Scenario& scenario) const override {
    return std::make_unique<OdeWorldFactory>(scenario);
  }
};

}  // namespace

std::unique_ptr<Engine> MakeOdeEngine() { return std::make_unique<OdeEngine>(); }

}  // namespace slidelab
