# The slidelab command: one folder per verb (run, inspect: check/modes/engines, compare, validate, synth_lab,
# batch, render) and common/ (options, plots, summary table, progress). The top layer: it sees every
# library below it.
set(sources
  common/gnuplot.cc common/overlay_plot.cc common/result_plot.cc
  common/all_commands.cc common/engine_progress.cc common/engine_settings_check.cc common/output_name.cc common/record_readout.cc
  common/scenario_options.cc common/summary_table.cc common/verb_flags.cc
  run/run_command.cc
  inspect/check_command.cc inspect/engines_command.cc inspect/modes_command.cc inspect/modes_report.cc
  compare/compare_command.cc compare/compare_plots.cc compare/compare_report.cc compare/compare_run.cc
  validate/validate_calibration.cc validate/validate_command.cc validate/validation_report.cc validate/profile_plot.cc
  synth_lab/synth_lab_command.cc
  batch/batch_cases.cc batch/batch_command.cc batch/batch_manifest.cc
  batch/batch_results.cc batch/batch_runner.cc
)
set(deps slidelab_engines slidelab_core CLI11::CLI11 Threads::Threads)
if(TARGET slidelab::render)
  list(APPEND sources render/render_command.cc)
  list(APPEND deps slidelab_render)
else()
  list(APPEND sources render/no_render_command.cc)
endif()
slidelab_layer(NAME cli_lib FOLDER cli SOURCES ${sources} DEPENDS ${deps})

add_executable(slidelab main.cc)
target_link_libraries(slidelab PRIVATE slidelab_cli_lib)
set_target_properties(slidelab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The physics engines' modules (cmake/SlidelabEngineModule.cmake), opened when an engine is first
# made, resolve their references to slidelab's own code against this executable: it exports its
# symbols, and the layers a module uses are linked whole (an archive member no verb references would
# otherwise be left out), so there is one copy of every global and exception type in the process.
get_property(engine_entry_layers GLOBAL PROPERTY SLIDELAB_ENGINE_ENTRY_LAYERS)  # each engine's entry and settings
set(module_host slidelab_base slidelab_model slidelab_compare slidelab_engine_api slidelab_physics ${engine_entry_layers})
set_target_properties(slidelab PROPERTIES ENABLE_EXPORTS ON)
foreach(layer IN LISTS module_host)
  set_property(TARGET slidelab PROPERTY LINK_LIBRARY_OVERRIDE_${layer} WHOLE_ARCHIVE)
endforeach()
get_property(engine_modules GLOBAL PROPERTY SLIDELAB_ENGINE_MODULES)
if(engine_modules)
  add_dependencies(slidelab ${engine_modules})  # built with the command, beside it
endif()
