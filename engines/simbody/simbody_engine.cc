#include "engines/simbody/simbody_engine.h"

#include "engines/simbody/factory.h"
#include "engines/physics/physics_engine.h"
#include "engines/simbody/simbody_config.h"
#include "engines/simbody/simbody_settings.h"
#include "engines/simbody/simbody_world.h"

namespace slidelab {

namespace {

// Simbody's part of a run: its settings, its world and what engine_info says of the mapping.
class SimbodyWorldFactory : public PhysicsWorldFactory {
 public:
  explicit SimbodyWorldFactory(const Scenario& scenario) : settings_(ReadSimbodySettings(scenario)) {}

  double step() const override { return settings_.step; }

  std::unique_ptr<PhysicsWorld> MakeWorld(const PhysicsPlan& plan, double table_start, double table_vel_start) override {
    return std::make_unique<SimbodyWorld>(plan, settings_, table_start, table_vel_start);
  }

  nlohmann::ordered_json Describe(const PhysicsPlan& plan) const override {
    nlohmann::ordered_json info;
    info["engine"] = "Simbody " SLIDELAB_SIMBODY_VERSION ", double precision, semi-explicit Euler at a fixed step";
    info["settings"] = SimbodySettingsJson(settings_);
    info["mapping"] = "base on a Slider mobilizer along the plane from Ground (rotation-free, as the native model); "
                      "plates on Slider mobilizers along x from the base";
    info["dynamics"] = settings_.realize_each_step
                           ? "Simbody realizes the state through Acceleration every step"
                           : "Simbody's M^-1 operator applied to the plates' forces each step, on the tree realized at "
                             "the start (sliders along one axis: constant mass matrix and gravity forces)";
    info["table"] = "kinematic, a box of the plan's size: its velocity over the step is the velocity the friction "
                    "drives the base to; a base past its end has no contact (no normal force, no friction)";
    info["contact"] = "the base's mobilizer carries it on the plane; normal force its reaction normal to the plane";
    if (plan.fixed_base) {
      info["fixed_base"] = "the base held at the table's velocity every step (a weld); the weld's force is the force "
                           "that takes";
    } else {
      info["friction"] = "the velocity-level Coulomb law of one row: the force that brings the base to the table's "
                         "velocity over the step (from Simbody's response of the tree to a force on the base), "
                         "clamped to the emulation's coefficient times the normal force; Simbody's own "
                         "static/kinetic switch (a transition velocity) is not used";
    }
    return info;
  }

 private:
  SimbodySettings settings_;
};

class SimbodyEngine : public PhysicsEngine {
 public:
  std::string name() const override { return "simbody"; }
  std::string description() const override { return SimbodyEngineDescription(); }

 protected:
  std::optional<std::string> AdapterCannotRun(const Scenario& scenario) const override {
    if (ReadSimbodySettings(scenario).base_rotation_free && scenario.interface.condition == InterfaceCondition::kFree) {
      return "engines.simbody.base_rotation free: the simbody engine's base is a slider on the plane, with no box "
             "contact that could rock (Simbody's rigid unilateral contacts are experimental: docs/engines.md); it "
             "models the rotation-free base only (base_rotation fixed)";
    }
    return std::nullopt;
  }

  std::unique_ptr<PhysicsWorldFactory> MakeWorldFactory(const Scenario& scenario) const override {
    return std::make_unique<SimbodyWorldFactory>(scenario);
  }
};

}  // namespace

std::unique_ptr<Engine> MakeSimbodyEngine() { return std::make_unique<SimbodyEngine>(); }

}  // namespace slidelab
