# The core, one library per layer along the data flow (docs/architecture.md). Each links only the
# layers below it, and sees only their headers (cmake/SlidelabLayer.cmake), so an include in the
# wrong direction fails to compile.
#
#   base     errors, atomic file writing, text reading and splitting, child processes, progress bar,
#            run progress, memory reuse
#   model    Scenario, friction, body model, table motion, Result, summary, extension sections
#   records  record formats and their numbers (io/records)
#   io       YAML, scenario loading and JSON, result CSV/JSON reading and writing
#   motion   stochastic records, intensity measures
#   solver   the exact event-located sliding solver, the decoupled formulation's equivalent motion
#   kernels  batch kernels (rigid block, one mode), switch curves, kmax, scenario -> kernel parameters
#   slammer  SLAMMER's rigid, decoupled and coupled schemes
#   signal   the zero-phase Butterworth filter, linear interpolation
#   compare  agreement metrics and verdicts, the compare section
#   lab      recordings, processing, validation metrics, calibration
#   analytic closed forms (used by the tests)

slidelab_layer(NAME base FOLDER core/base
  SOURCES atomic_file.cc child_process.cc content_hash.cc memory_reuse.cc parallel_for.cc progress_bar.cc run_progress.cc
          text_file.cc text_split.cc
  DEPENDS Threads::Threads)
slidelab_generated_header(slidelab_base ${CMAKE_CURRENT_SOURCE_DIR}/base/version.h.in core/base/version.h)

slidelab_layer(NAME model FOLDER core/model
  SOURCES scenario.cc scenario_sections.cc body_model.cc table_motion.cc result.cc summary.cc metrics_window.cc
  DEPENDS slidelab_base Eigen3::Eigen nlohmann_json::nlohmann_json)

slidelab_layer(NAME records FOLDER core/io/records
  SOURCES record_numbers.cc record_reader.cc cosmos_record.cc knet_record.cc time_series_record.cc
  DEPENDS slidelab_model)

slidelab_layer(NAME io FOLDER core/io
  SOURCES yaml_reader.cc yaml_document.cc scenario_loader.cc scenario_json.cc scenario_hash.cc result_reader.cc result_writer.cc
  DEPENDS slidelab_records yaml-cpp fmt::fmt)

slidelab_layer(NAME motion FOLDER core/motion
  SOURCES stochastic_motion.cc intensity_measures.cc
  DEPENDS slidelab_model)

slidelab_layer(NAME solver FOLDER core/solver
  SOURCES sliding_solver.cc phase_dynamics.cc switch_locator.cc slip_integrator.cc linear_response.cc hermite_extremum.cc
          equivalent_motion.cc
  DEPENDS slidelab_model)

slidelab_layer(NAME kernels FOLDER core/kernels
  SOURCES rigid_block_kernel.cc damped_mode.cc switch_curve.cc modal_sliding_kernel.cc modal_kmax.cc
          kernel_parameters.cc kmax.cc
  DEPENDS slidelab_solver)

slidelab_layer(NAME slammer FOLDER core/slammer
  SOURCES rigid_scheme.cc decoupled_scheme.cc coupled_scheme.cc
  DEPENDS slidelab_base)

slidelab_layer(NAME signal FOLDER core/signal
  SOURCES butterworth.cc interpolation.cc
  DEPENDS slidelab_base)

slidelab_layer(NAME compare FOLDER core/compare
  SOURCES compare_metrics.cc compare_section.cc compare_verdicts.cc
  DEPENDS slidelab_model slidelab_signal fmt::fmt)

slidelab_layer(NAME lab FOLDER core/lab
  SOURCES lab_recording.cc lab_processing.cc validation_metrics.cc response_lag.cc space_filling.cc levenberg_marquardt.cc residual_correlation.cc calibration.cc calibration_profile.cc
    synthetic_recording.cc
  DEPENDS slidelab_io slidelab_signal fmt::fmt)

slidelab_layer(NAME analytic FOLDER core/analytic
  SOURCES rigid_block.cc harmonic_response.cc
  DEPENDS slidelab_model)

# Everything in core, for the programs at the top (cli, tests, benchmarks).
add_library(slidelab_core INTERFACE)
add_library(slidelab::core ALIAS slidelab_core)
target_link_libraries(slidelab_core INTERFACE slidelab_base slidelab_model slidelab_records slidelab_io
  slidelab_motion slidelab_solver slidelab_kernels slidelab_slammer slidelab_signal slidelab_compare slidelab_lab
  slidelab_analytic)
