#pragma once
// The PhysicsPlan as DART (6.12) skeletons in a DART world. DART's conventions (full box sizes, the
// table as a velocity-actuated joint, the contact's process-wide parameters, the constraint forces
// read from the base's generalized coordinates) stay in dart_world.cc.

#include <memory>

#include "engines/dart/dart_settings.h"
#include "engines/physics/physics_plan.h"
#include "engines/physics/physics_world.h"

namespace slidelab {

class DartWorld : public PhysicsWorld {
 public:
  DartWorld(const PhysicsPlan& plan, const DartSettings& settings, double table_start, double table_vel_start);
  ~DartWorld() override;

  WorldState Initial() const override;
  WorldState Step(const StepCommand& command) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slidelab
