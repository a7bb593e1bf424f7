# The physics engines' tests sit under the engines' switches: a build without them has no such tests
# (rather than tests that skip themselves into passing).
slidelab_add_test(stick_slip_emulation_test stick_slip_emulation_test.cc)
if(SLIDELAB_WITH_BULLET OR SLIDELAB_WITH_ODE)
  slidelab_add_test(physics_engine_agreement_test physics_engine_agreement_test.cc)
endif()
if(SLIDELAB_WITH_BULLET OR SLIDELAB_WITH_ODE)
  slidelab_add_test(physics_capabilities_test physics_capabilities_test.cc)
  slidelab_add_test(physics_energy_test physics_energy_test.cc)
endif()
