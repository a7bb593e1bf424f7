#include "engines/mujoco/mujoco_engine.h"

#include "engines/mujoco/factory.h"
#include "engines/mujoco/mujoco_config.h"
#include "engines/mujoco/mujoco_runtime.h"
#include "engines/mujoco/mujoco_settings.h"
#include "engines/mujoco/mujoco_world.h"
#include "engines/physics/physics_engine.h"

namespace slidelab {

namespace {

// MuJoCo's part of a run: its settings, its world, what engine_info says of the mapping and the
// warnings MuJoCo reported.
class MujocoWorldFactory : public PhysicsWorldFactory {
 public:
  explicit MujocoWorldFactory(const Scenario& scenario) : settings_(ReadMujocoSettings(scenario)) {}

  double step() const override { return settings_.step; }

  std::unique_ptr<PhysicsWorld> MakeWorld(const PhysicsPlan& plan, double table_start, double table_vel_start) override {
    TakeMujocoWarnings();  // only this run's warnings reach its engine_info
    return std::make_unique<MujocoWorld>(plan, settings_, table_start, table_vel_start);
  }

  nlohmann::ordered_json Describe(const PhysicsPlan& plan) const override {
    nlohmann::ordered_json info;
    info["engine"] = "MuJoCo " SLIDELAB_MUJOCO_VERSION ", double precision, Euler integrator";
    info["settings"] = MujocoSettingsJson(settings_);
    info["mapping"] = "base on slide joints z then x relative to the table (rotation-free, as the native model); "
                      "plates on slide joints along x";
    if (plan.fixed_base) {
      info["fixed_base"] = "the base's x joint welded by its dry friction with a 1e9 N limit (never slips); the "
                           "weld's force is that joint's constraint force";
    }
    info["table"] = "a body on a slide joint along x, 1e7 times the body's mass, its position and velocity set "
                    "before each step (a mocap body has no velocity in contacts), its weight along x cancelled";
    info["contact"] = "box-box, frictionless (condim 1), soft (solref time constant "
                      "engines.mujoco.contact_timeconst, damping ratio 1, default solimp); the base starts at the "
                      "depth where it carries the body's weight; normal force the constraint force on the base's "
                      "z joint of the step's own solve";
    if (!plan.fixed_base) {
      info["friction"] = "MuJoCo's dry friction (frictionloss) on the base's x joint, which is relative to the "
                         "table, its limit set each step to the emulation's coefficient times the contact's last "
                         "normal force, noslip post-solver off by default (MuJoCo's frictional "
                         "contact lifts a sliding base: docs/engines.md)";
    }
    return info;
  }

  void AddAfterRun(nlohmann::ordered_json* info) override { (*info)["warnings"] = TakeMujocoWarnings(); }

 private:
  MujocoSettings settings_;
};

class MujocoEngine : public PhysicsEngine {
 public:
  std::string name() const override { return "mujoco"; }
  std::string description() const override { return MujocoEngineDescription(); }

 protected:
  std::optional<std::string> AdapterCannotRun(const Scenario& scenario) const override {
    if (ReadMujocoSettings(scenario).base_rotation_free && scenario.interface.condition == InterfaceCondition::kFree) {
      return "engines.mujoco.base_rotation free: a rocking base needs MuJoCo's frictional contact, which lifts a "
             "sliding base off the table (on agreement_rigid_stick_slip the base lost the table on 581 of 2000 "
             "rows); the mujoco engine models the rotation-free base only (base_rotation fixed)";
    }
    return std::nullopt;
  }

  std::unique_ptr<PhysicsWorldFactory> MakeWorldFactory(const Scenario& scenario) const override {
    return std::make_unique<MujocoWorldFactory>(scenario);
  }
};

}  // namespace

std::unique_ptr<Engine> MakeMujocoEngine() { return std::make_unique<MujocoEngine>(); }

}  // namespace slidelab
