configure_file(version.h.in ${CMAKE_BINARY_DIR}/generated/core/version.h @ONLY)

add_library(slidelab_core
  atomic_file.cc
  memory_reuse.cc
  body_model.cc
  compare_metrics.cc
  compare_section.cc
  compare_verdicts.cc
  calibration.cc
  lab_processing.cc
  lab_recording.cc
  levenberg_marquardt.cc
  linear_response.cc
  cosmos_record.cc
  damped_mode.cc
  modal_kmax.cc
  modal_sliding_kernel.cc
  switch_curve.cc
  intensity_measures.cc
  knet_record.cc
  record_numbers.cc
  record_reader.cc
  rigid_block_kernel.cc
  slammer_scheme.cc
  slammer_decoupled.cc
  slammer_coupled.cc
  result.cc
  result_reader.cc
  result_writer.cc
  scenario.cc
  scenario_json.cc
  scenario_loader.cc
  scenario_sections.cc
  sliding_solver.cc
  slip_integrator.cc
  stochastic_motion.cc
  summary.cc
  analytic/rigid_block.cc
  analytic/harmonic_response.cc
  table_motion.cc
  validation_metrics.cc
  yaml_reader.cc
)
add_library(slidelab::core ALIAS slidelab_core)
target_include_directories(slidelab_core PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(slidelab_core PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json fmt::fmt)
