#pragma once
// The PhysicsPlan as a Simbody multibody tree. Simbody's conventions (mobilizers and their frames,
// its multipliers' sign, the constraint that carries the friction) stay in simbody_world.cc.

#include <memory>

#include "engines/physics/physics_plan.h"
#include "engines/physics/physics_world.h"
#include "engines/simbody/simbody_settings.h"

namespace slidelab {

class SimbodyWorld : public PhysicsWorld {
 public:
  SimbodyWorld(const PhysicsPlan& plan, const SimbodySettings& settings, double table_start, double table_vel_start);
  ~SimbodyWorld() override;

  WorldState Initial() const override;
  WorldState Step(const StepCommand& command) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slidelab
