add_library(slidelab_cli_lib
  batch_cases.cc
  batch_command.cc
  batch_kmax.cc
  batch_modal.cc
  batch_manifest.cc
  batch_results.cc
  batch_runner.cc
  check_command.cc
  compare_command.cc
  compare_plots.cc
  compare_report.cc
  compare_run.cc
  engines_command.cc
  modes_command.cc
  gnuplot.cc
  modes_report.cc
  overlay_plot.cc
  progress_bar.cc
  result_plot.cc
  run_command.cc
  scenario_options.cc
  summary_table.cc
  validate_calibration.cc
  validate_command.cc
  validation_report.cc
)
find_package(Threads REQUIRED)
target_link_libraries(slidelab_cli_lib PUBLIC slidelab::engines CLI11::CLI11 Threads::Threads)
if(TARGET slidelab::render)
  target_sources(slidelab_cli_lib PRIVATE render_command.cc)
  target_link_libraries(slidelab_cli_lib PUBLIC slidelab::render)
else()
  target_sources(slidelab_cli_lib PRIVATE no_render_command.cc)
endif()

add_executable(slidelab main.cc)
target_link_libraries(slidelab PRIVATE slidelab_cli_lib)
set_target_properties(slidelab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
