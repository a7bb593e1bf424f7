slidelab_add_test(native_closed_form_test native/native_closed_form_test.cc)
slidelab_add_test(native_invariants_test native/native_invariants_test.cc)
slidelab_add_test(engine_test api/engine_test.cc)
slidelab_add_test(engine_progress_test api/engine_progress_test.cc)

# The physics engines' tests are parameterized over the compiled physics engines (from the registry)
# and sit under their switches: a build without any has no such tests (rather than tests that skip
# themselves into passing); engine_availability_test checks the switches against the registry.
slidelab_add_test(stick_slip_emulation_test physics/stick_slip_emulation_test.cc)
slidelab_add_test(physics_run_test physics/physics_run_test.cc)
slidelab_add_test(engine_availability_test api/engine_availability_test.cc)
list(JOIN SLIDELAB_COMPILED_PHYSICS_ENGINES "," compiled_physics_engines)
target_compile_definitions(engine_availability_test PRIVATE
  SLIDELAB_COMPILED_PHYSICS_ENGINES="${compiled_physics_engines}")
slidelab_add_test(engine_entries_test api/engine_entries_test.cc)
if(SLIDELAB_COMPILED_PHYSICS_ENGINES)
  slidelab_add_test(physics_engine_agreement_test physics/physics_engine_agreement_test.cc)
  slidelab_add_test(physics_capabilities_test physics/physics_capabilities_test.cc)
  slidelab_add_test(physics_energy_test physics/physics_energy_test.cc)
endif()
# What only one adapter does, under its own switch.
if(SLIDELAB_WITH_ODE)
  slidelab_add_test(ode_stepper_test ode/ode_stepper_test.cc)
endif()
slidelab_add_test(modal_body_test native/modal_body_test.cc)
slidelab_add_test(slammer_scheme_test native/slammer_scheme_test.cc)
slidelab_add_test(bundled_records_test native/bundled_records_test.cc)
slidelab_add_test(slammer_flexible_test native/slammer_flexible_test.cc)
