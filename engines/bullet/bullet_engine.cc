#include "engines/bullet/bullet_engine.h"

#include "engines/bullet/bullet_config.h"
#include "engines/bullet/bullet_settings.h"
#include "engines/bullet/bullet_world.h"
#include "engines/physics/physics_capabilities.h"
#include "engines/physics/physics_run.h"

namespace slidelab {

namespace {

class BulletEngine : public Engine {
 public:
  std::string name() const override { return "bullet"; }
  std::string description() const override { return BulletEngineDescription(); }
  std::optional<std::string> CannotRun(const Scenario& scenario) const override {
    return PhysicsEngineCannotRun(name(), scenario);
  }

 protected:
  Result DoRun(const Scenario& scenario) const override {
    const BulletSettings settings = ReadBulletSettings(scenario);
    const PhysicsPlan plan = BuildPhysicsPlan(scenario, settings.step, "engines.bullet.step");
    const TableMotion table = TableMotion::FromExcitation(scenario.excitation);
    const double table_vel_start = (table.displacement(plan.step) - table.displacement(0.0)) / plan.step;
    BulletWorld world(plan, settings, table.displacement(0.0), table_vel_start);
    Result result = MakeResult(name(), scenario);
    const PhysicsRunStats stats = RunPhysics(plan, table, &world, &result);

    nlohmann::ordered_json info;
    info["engine"] = "Bullet " SLIDELAB_BULLET_VERSION " Featherstone btMultiBody, double precision";
    info["settings"] = BulletSettingsJson(settings);
    info["mapping"] =
        settings.base_rotation_free && !plan.fixed_base
            ? "floating base box that may rock (differs from the native model, which has no rocking); plates on "
              "prismatic x links"
            : "base on a prismatic z carriage then prismatic x (rotation-free, as the native model); plates on "
              "prismatic x links";
    if (settings.base_rotation_free && !plan.fixed_base) {
      info["differs_from_native"] = "engines.bullet.base_rotation is free: the base may rock and lift, which the "
                                    "native formulation excludes";
    }
    if (plan.fixed_base) info["fixed_base"] = "the base's x joint welded to the table by an unbounded velocity motor";
    info["table"] = "kinematic box, its pose set once per stepSimulation call (velocity consistent with positions)";
    info["contact"] = "box-box through GJK with polyhedral face clipping, friction = base coefficient x table 1 "
                      "(Bullet multiplies them; written into persisting contact points each step), two friction "
                      "directions, no friction anchors, restitution 0";
    info["multibody_damping"] = "linear and angular 0";
    info["channels"] = PhysicsChannelNotes(plan);
    info["slip_starts"] = stats.slip_starts;
    result.engine_info = info;
    return result;
  }
};

}  // namespace

std::string BulletEngineDescription() {
  return "Bullet " SLIDELAB_BULLET_VERSION " Featherstone multibody (double precision) on a kinematic table, "
         "static/kinetic friction emulated";
}

std::unique_ptr<Engine> MakeBulletEngine() { return std::make_unique<BulletEngine>(); }

}  // namespace slidelab
