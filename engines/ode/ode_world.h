#pragma once
// The PhysicsPlan as an ODE (double precision) world. ODE's conventions (full box lengths, friction as
// a coefficient only with dContactApprox1, slider sign, feedback on body 1) stay in ode_world.cc.

#include <memory>

#include "engines/ode/ode_settings.h"
#include "engines/physics/physics_plan.h"
#include "engines/physics/physics_world.h"

namespace slidelab {

class OdeWorld : public PhysicsWorld {
 public:
  OdeWorld(const PhysicsPlan& plan, const OdeSettings& settings, double table_start, double table_vel_start);
  ~OdeWorld() override;

  WorldState Initial() const override;
  WorldState Step(const StepCommand& command) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slidelab
