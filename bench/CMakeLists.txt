add_executable(native_bench native_bench.cc)
target_link_libraries(native_bench PRIVATE slidelab::engines benchmark::benchmark)
target_compile_definitions(native_bench PRIVATE SLIDELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               SLIDELAB_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
