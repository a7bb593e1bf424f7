# The layering is enforced by the compiler (cmake/SlidelabLayer.cmake); these tests prove it. Each
# probe is one source file that includes one header, compiled as if it belonged to a layer (linked
# to that layer's target, outside the default build). A probe that includes a header of a layer
# below must compile; one that reaches across or upward must fail with "No such file", which is
# what a wrong-direction include in real code gets.
function(slidelab_layer_probe name layer header expect)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/${name}.cc)
  file(WRITE ${source} "#include \"${header}\"\nint slidelab_layer_probe_${name}() { return 0; }\n")
  add_library(${name} OBJECT EXCLUDE_FROM_ALL ${source})
  target_link_libraries(${name} PRIVATE ${layer})
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ${name})
  if(expect STREQUAL "fails")
    set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "No such file or directory")
  endif()
  set_tests_properties(${name} PROPERTIES LABELS layers)
endfunction()

# Allowed: a layer includes its own headers and those of the layers below it.
slidelab_layer_probe(layer_kernels_sees_base slidelab_kernels core/base/error.h compiles)
slidelab_layer_probe(layer_kernels_sees_solver slidelab_kernels core/solver/equivalent_motion.h compiles)
slidelab_layer_probe(layer_lab_sees_io slidelab_lab core/io/scenario_loader.h compiles)
slidelab_layer_probe(layer_native_sees_api slidelab_native engines/api/engine.h compiles)
slidelab_layer_probe(layer_physics_sees_api slidelab_physics engines/api/engine.h compiles)
slidelab_layer_probe(layer_bullet_sees_physics slidelab_bullet engines/physics/physics_engine.h compiles)
slidelab_layer_probe(layer_compare_sees_signal slidelab_compare core/signal/butterworth.h compiles)
# Refused: upward or sideways.
slidelab_layer_probe(layer_model_not_solver slidelab_model core/solver/sliding_solver.h fails)
slidelab_layer_probe(layer_kernels_not_lab slidelab_kernels core/lab/calibration.h fails)
slidelab_layer_probe(layer_signal_not_model slidelab_signal core/model/result.h fails)
slidelab_layer_probe(layer_solver_not_io slidelab_solver core/io/scenario_loader.h fails)
slidelab_layer_probe(layer_solver_not_kernels slidelab_solver core/kernels/kernel_parameters.h fails)
slidelab_layer_probe(layer_records_not_io slidelab_records core/io/scenario_loader.h fails)
slidelab_layer_probe(layer_physics_not_native slidelab_physics engines/native/native_problem.h fails)
slidelab_layer_probe(layer_bullet_not_ode slidelab_bullet engines/ode/ode_settings.h fails)
slidelab_layer_probe(layer_physics_not_bullet slidelab_physics engines/bullet/bullet_settings.h fails)
slidelab_layer_probe(layer_mujoco_not_ode slidelab_mujoco engines/ode/ode_settings.h fails)
slidelab_layer_probe(layer_dart_not_bullet slidelab_dart engines/bullet/bullet_settings.h fails)
slidelab_layer_probe(layer_simbody_not_mujoco slidelab_simbody engines/mujoco/mujoco_settings.h fails)
slidelab_layer_probe(layer_api_not_registry_list slidelab_engine_api engines/builtin_engines.h fails)
slidelab_layer_probe(layer_render_not_engines slidelab_render engines/api/engine.h fails)
slidelab_layer_probe(layer_core_not_cli slidelab_lab cli/common/commands.h fails)
