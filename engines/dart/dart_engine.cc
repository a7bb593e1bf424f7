#include "engines/dart/dart_engine.h"

#include "engines/dart/factory.h"
#include "engines/dart/dart_config.h"
#include "engines/dart/dart_settings.h"
#include "engines/dart/dart_world.h"
#include "engines/physics/physics_engine.h"

namespace slidelab {

namespace {

// DART's part of a run: its settings, its world, what engine_info says of the mapping.
class DartWorldFactory : public PhysicsWorldFactory {
 public:
  explicit DartWorldFactory(const Scenario& scenario) : settings_(ReadDartSettings(scenario)) {}

  double step() const override { return settings_.step; }

  std::unique_ptr<PhysicsWorld> MakeWorld(const PhysicsPlan& plan, double table_start, double table_vel_start) override {
    return std::make_unique<DartWorld>(plan, settings_, table_start, table_vel_start);
  }

  nlohmann::ordered_json Describe(const PhysicsPlan& plan) const override {
    nlohmann::ordered_json info;
    info["engine"] = "DART " SLIDELAB_DART_VERSION ", double precision, semi-implicit Euler, boxed LCP (" +
                     settings_.lcp_solver + ")";
    info["settings"] = DartSettingsJson(settings_);
    info["mapping"] = "base on a translational joint (x, y, z, no rotation, as the native model); plates on "
                      "prismatic joints along x from the base";
    info["table"] = "its own skeleton on a prismatic joint along x with DART's VELOCITY actuator: its position "
                    "and velocity set before each step, no reaction from the body";
    info["contact"] = "box-box through DART's " + settings_.collision +
                      " collision detector, one contact point (the base only translates), restitution 0, "
                      "friction coefficient the emulation's on both shapes; normal and friction forces the "
                      "step's constraint impulses on the base's z and x coordinates over the step";
    if (plan.fixed_base) {
      info["fixed_base"] = "the base welded by the contact's friction with coefficient 1000 (it never slips); a "
                           "WeldJointConstraint's rotational rows would act on nothing and make the LCP fail";
    }
    return info;
  }

 private:
  DartSettings settings_;
};

class DartEngine : public PhysicsEngine {
 public:
  std::string name() const override { return "dart"; }
  std::string description() const override { return DartEngineDescription(); }

 protected:
  std::optional<std::string> AdapterCannotRun(const Scenario& scenario) const override {
    if (ReadDartSettings(scenario).base_rotation_free && scenario.interface.condition == InterfaceCondition::kFree) {
      return "engines.dart.base_rotation free: the dart engine models the rotation-free base only "
             "(base_rotation fixed); a rocking base is not implemented in this adapter";
    }
    return std::nullopt;
  }

  std::unique_ptr<PhysicsWorldFactory> MakeWorldFactory(const Scenario& scenario) const override {
    return std::make_unique<DartWorldFactory>(scenario);
  }
};

}  // namespace

std::unique_ptr<Engine> MakeDartEngine() { return std::make_unique<DartEngine>(); }

}  // namespace slidelab
