# Engine-neutral support of the physics engines (no Bullet or ODE types): the scenario-to-bodies plan,
# the static/kinetic emulation, the driver, channels and energies, capabilities, and the one
# PhysicsEngine (an Engine, hence engine_api) every adapter derives from with its world factory.
slidelab_layer(NAME physics FOLDER engines/physics
  SOURCES physics_plan.cc stick_slip_emulation.cc channel_recorder.cc physics_run.cc physics_capabilities.cc
          physics_engine.cc physics_agreement.cc physics_validity.cc
  DEPENDS slidelab_engine_api)
