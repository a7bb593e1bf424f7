#pragma once
// The PhysicsPlan as a Bullet (double precision) Featherstone world. Bullet's conventions (half
// extents, friction multiplied between the two bodies, z up, joint order) stay in bullet_world.cc.

#include <memory>

#include "engines/bullet/bullet_settings.h"
#include "engines/physics/physics_plan.h"
#include "engines/physics/physics_world.h"

namespace slidelab {

class BulletWorld : public PhysicsWorld {
 public:
  BulletWorld(const PhysicsPlan& plan, const BulletSettings& settings, double table_start, double table_vel_start);
  ~BulletWorld() override;

  WorldState Initial() const override;
  WorldState Step(const StepCommand& command) override;
  double velocity_clamp() const override;  // btMultiBody's maximum coordinate velocity

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slidelab
