#pragma once
// The PhysicsPlan as a MuJoCo (double precision) model. MuJoCo's conventions (half sizes, the
// geoms' friction mixed by priority, the contact frame's row order and sign, the table as a heavy body
// on a slide joint set each step) stay in mujoco_world.cc.

#include <memory>

#include "engines/mujoco/mujoco_settings.h"
#include "engines/physics/physics_plan.h"
#include "engines/physics/physics_world.h"

namespace slidelab {

class MujocoWorld : public PhysicsWorld {
 public:
  MujocoWorld(const PhysicsPlan& plan, const MujocoSettings& settings, double table_start, double table_vel_start);
  ~MujocoWorld() override;

  WorldState Initial() const override;
  WorldState Step(const StepCommand& command) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slidelab
