#pragma once
// The one Engine of every physics adapter: CannotRun checks what no physics engine can emulate, then
// the adapter's own limits; DoRun reads the adapter's settings, builds the engine-neutral plan, has the
// adapter's world factory build the world, runs the shared driver (physics_run.h) and writes
// engine_info. An adapter (engines/<name>/) only translates: settings, world, its notes.

#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "engines/api/engine.h"
#include "engines/physics/physics_plan.h"
#include "engines/physics/physics_world.h"

namespace slidelab {

// One run's worlds, made by the adapter from the scenario (its engines.<name> settings read once).
class PhysicsWorldFactory {
 public:
  virtual ~PhysicsWorldFactory() = default;
  // s, the engine's fixed step (its setting engines.<name>.step).
  virtual double step() const = 0;
  // The world of `plan`, the table at `table_start` (m) moving at `table_vel_start` (m/s).
  virtual std::unique_ptr<PhysicsWorld> MakeWorld(const PhysicsPlan& plan, double table_start,
                                                  double table_vel_start) = 0;
  // engine_info's first keys: the engine and its version, settings, mapping, contact model.
  virtual nlohmann::ordered_json Describe(const PhysicsPlan& plan) const = 0;
  // Keys after the shared ones, once the world is gone (e.g. warnings the engine reported); none by default.
  virtual void AddAfterRun(nlohmann::ordered_json* /*info*/) {}
};

class PhysicsEngine : public Engine {
 public:
  std::optional<std::string> CannotRun(const Scenario& scenario) const final;
  // engines.<name>.step must divide simulation.output_dt.
  std::optional<SettingProblem> CheckSettings(const Scenario& scenario) const final;

 protected:
  // What this adapter refuses beyond what every physics engine does (nothing by default).
  virtual std::optional<std::string> AdapterCannotRun(const Scenario& /*scenario*/) const { return std::nullopt; }
  virtual std::unique_ptr<PhysicsWorldFactory> MakeWorldFactory(const Scenario& scenario) const = 0;

 private:
  Result DoRun(const Scenario& scenario, RunProgress& progress) const final;
};

}  // namespace slidelab
