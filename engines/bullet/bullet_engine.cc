#include "engines/bullet/bullet_engine.h"

#include "engines/bullet/factory.h"
#include "engines/bullet/bullet_config.h"
#include "engines/bullet/bullet_settings.h"
#include "engines/bullet/bullet_world.h"
#include "engines/physics/physics_engine.h"

namespace slidelab {

namespace {

// Bullet's part of a run: its settings, its world and what engine_info says of the mapping.
class BulletWorldFactory : public PhysicsWorldFactory {
 public:
  explicit BulletWorldFactory(const Scenario& scenario) : settings_(ReadBulletSettings(scenario)) {}

  double step() const override { return settings_.step; }

  std::unique_ptr<PhysicsWorld> MakeWorld(const PhysicsPlan& plan, double table_start, double table_vel_start) override {
    return std::make_unique<BulletWorld>(plan, settings_, table_start, table_vel_start);
  }

  nlohmann::ordered_json Describe(const PhysicsPlan& plan) const override {
    nlohmann::ordered_json info;
    info["engine"] = "Bullet " SLIDELAB_BULLET_VERSION " Featherstone btMultiBody, double precision";
    info["settings"] = BulletSettingsJson(settings_);
    info["mapping"] =
        settings_.base_rotation_free && !plan.fixed_base
            ? "floating base box that may rock (differs from the native model, which has no rocking); plates on "
              "prismatic x links"
            : "base on a prismatic z carriage then prismatic x (rotation-free, as the native model); plates on "
              "prismatic x links";
    if (settings_.base_rotation_free && !plan.fixed_base) {
      info["differs_from_native"] = "engines.bullet.base_rotation is free: the base may rock and lift, which the "
                                    "native formulation excludes";
    }
    if (plan.fixed_base) info["fixed_base"] = "the base's x joint welded to the table by an unbounded velocity motor";
    info["table"] = "kinematic box, its pose set once per stepSimulation call (velocity consistent with positions)";
    info["contact"] = "box-box through GJK with polyhedral face clipping, friction = base coefficient x table 1 "
                      "(Bullet multiplies them; written into persisting contact points each step), two friction "
                      "directions, no friction anchors, restitution 0";
    info["multibody_damping"] = "linear and angular 0";
    return info;
  }

 private:
  BulletSettings settings_;
};

class BulletEngine : public PhysicsEngine {
 public:
  std::string name() const override { return "bullet"; }
  std::string description() const override { return BulletEngineDescription(); }

 protected:
  std::unique_ptr<PhysicsWorldFactory> MakeWorldFactory(const Scenario& scenario) const override {
    return std::make_unique<BulletWorldFactory>(scenario);
  }
};

}  // namespace

std::unique_ptr<Engine> MakeBulletEngine() { return std::make_unique<BulletEngine>(); }

}  // namespace slidelab
