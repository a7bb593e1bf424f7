# Benchmarks: Google Benchmark programs and whole-command timing scripts, never timed tests.
if(TARGET slidelab::render)
  add_executable(render_frame_bench render_frame_bench.cc)
  target_link_libraries(render_frame_bench PRIVATE slidelab::render slidelab::engines benchmark::benchmark)
  target_compile_definitions(render_frame_bench PRIVATE SLIDELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
