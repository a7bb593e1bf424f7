# Google Benchmark programs (never timed tests).
add_executable(physics_engine_bench physics_engine_bench.cc)
target_link_libraries(physics_engine_bench PRIVATE benchmark::benchmark slidelab::engines)
target_compile_definitions(physics_engine_bench PRIVATE SLIDELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
