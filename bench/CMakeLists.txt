# Google Benchmark programs (never timed tests) and whole-command timing scripts (render_study.sh).
add_executable(native_bench native_bench.cc bench_main.cc)
target_link_libraries(native_bench PRIVATE slidelab::engines slidelab::core benchmark::benchmark)
target_compile_definitions(native_bench PRIVATE SLIDELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               )

add_executable(physics_engine_bench physics_engine_bench.cc)
target_link_libraries(physics_engine_bench PRIVATE benchmark::benchmark slidelab::engines slidelab::core)
target_compile_definitions(physics_engine_bench PRIVATE SLIDELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(batch_bench batch_bench.cc bench_main.cc)
target_link_libraries(batch_bench PRIVATE slidelab_cli_lib benchmark::benchmark)
if(TARGET slidelab::render)
  add_executable(render_frame_bench render_frame_bench.cc)
  target_link_libraries(render_frame_bench PRIVATE slidelab::render slidelab::engines slidelab::core benchmark::benchmark)
  target_compile_definitions(render_frame_bench PRIVATE SLIDELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

add_executable(calibration_bench calibration_bench.cc bench_main.cc)
target_link_libraries(calibration_bench PRIVATE slidelab_cli_lib benchmark::benchmark)
target_compile_definitions(calibration_bench PRIVATE SLIDELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
