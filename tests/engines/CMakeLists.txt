slidelab_add_test(native_closed_form_test native_closed_form_test.cc)
slidelab_add_test(native_invariants_test native_invariants_test.cc)

# The physics engines' tests sit under the engines' switches: a build without them has no such tests
# (rather than tests that skip themselves into passing); engine_availability_test checks the switches.
slidelab_add_test(stick_slip_emulation_test stick_slip_emulation_test.cc)
slidelab_add_test(physics_run_test physics_run_test.cc)
slidelab_add_test(engine_availability_test engine_availability_test.cc)
target_compile_definitions(engine_availability_test PRIVATE
  SLIDELAB_EXPECT_BULLET=$<BOOL:${SLIDELAB_WITH_BULLET}>
  SLIDELAB_EXPECT_ODE=$<BOOL:${SLIDELAB_WITH_ODE}>)
if(SLIDELAB_WITH_BULLET OR SLIDELAB_WITH_ODE)
  slidelab_add_test(physics_engine_agreement_test physics_engine_agreement_test.cc)
  slidelab_add_test(physics_capabilities_test physics_capabilities_test.cc)
  target_compile_definitions(physics_capabilities_test PRIVATE SLIDELAB_TEST_ODE=$<BOOL:${SLIDELAB_WITH_ODE}>)
  slidelab_add_test(physics_energy_test physics_energy_test.cc)
endif()
slidelab_add_test(modal_body_test modal_body_test.cc)
slidelab_add_test(slammer_scheme_test slammer_scheme_test.cc)
slidelab_add_test(shared_records_test shared_records_test.cc)
slidelab_add_test(slammer_flexible_test slammer_flexible_test.cc)
