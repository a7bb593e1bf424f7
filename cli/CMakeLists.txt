add_library(slidelab_cli_lib
  check_command.cc
  compare_command.cc
  compare_plots.cc
  compare_report.cc
  compare_run.cc
  engines_command.cc
  modes_command.cc
  modes_report.cc
  overlay_plot.cc
  result_plot.cc
  run_command.cc
  scenario_options.cc
  summary_table.cc
  validate_calibration.cc
  validate_command.cc
  validation_report.cc
)
target_link_libraries(slidelab_cli_lib PUBLIC slidelab::engines CLI11::CLI11)

add_executable(slidelab main.cc)
target_link_libraries(slidelab PRIVATE slidelab_cli_lib)
set_target_properties(slidelab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
