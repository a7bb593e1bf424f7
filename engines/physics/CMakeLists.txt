# Engine-neutral support of the physics engines (no Bullet or ODE types): the scenario-to-bodies plan,
# the static/kinetic emulation, the driver, channels and energies, capabilities.
add_library(slidelab_physics
  physics_plan.cc
  stick_slip_emulation.cc
  channel_recorder.cc
  physics_run.cc
  physics_capabilities.cc
)
add_library(slidelab::physics ALIAS slidelab_physics)
target_link_libraries(slidelab_physics PUBLIC slidelab::core)
