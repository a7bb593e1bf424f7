# Google Benchmark programs (never timed tests) and whole-command timing scripts (render_study.sh).
add_executable(native_bench native_bench.cc coupled_floor_bench.cc bench_main.cc)
target_link_libraries(native_bench PRIVATE slidelab_linked_engines slidelab::engines slidelab::core benchmark::benchmark)
target_compile_definitions(native_bench PRIVATE SLIDELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               )

add_executable(physics_engine_bench physics_engine_bench.cc)
target_link_libraries(physics_engine_bench PRIVATE slidelab_linked_engines benchmark::benchmark slidelab::engines slidelab::core)
target_compile_definitions(physics_engine_bench PRIVATE SLIDELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(batch_bench batch_bench.cc bench_main.cc)
target_link_libraries(batch_bench PRIVATE slidelab_linked_engines slidelab_cli_lib benchmark::benchmark)
if(TARGET slidelab::render)
  add_executable(render_frame_bench render_frame_bench.cc)
  target_link_libraries(render_frame_bench PRIVATE slidelab_linked_engines slidelab::render slidelab::engines slidelab::core benchmark::benchmark)
  target_compile_definitions(render_frame_bench PRIVATE SLIDELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# Each physics engine's bare loop beside its adapter (issue 18). A bare loop talks to its engine
# directly, so it links the engine's library itself; an engine built without (SLIDELAB_WITH_<ENGINE>
# OFF) has no bare loop.
add_executable(physics_bare_bench physics_bare_bench.cc bare/bare_input.cc)
target_link_libraries(physics_bare_bench PRIVATE slidelab_linked_engines benchmark::benchmark slidelab::engines slidelab::core)
target_compile_definitions(physics_bare_bench PRIVATE SLIDELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(SLIDELAB_WITH_BULLET)
  pkg_check_modules(BARE_BULLET REQUIRED IMPORTED_TARGET bullet-float64)
  target_sources(physics_bare_bench PRIVATE bare/bullet_bare_loop.cc)
  target_link_libraries(physics_bare_bench PRIVATE PkgConfig::BARE_BULLET)
  target_compile_definitions(physics_bare_bench PRIVATE SLIDELAB_BARE_BULLET)
endif()
if(SLIDELAB_WITH_ODE)
  pkg_check_modules(BARE_ODE REQUIRED IMPORTED_TARGET ode)
  target_sources(physics_bare_bench PRIVATE bare/ode_bare_loop.cc)
  target_link_libraries(physics_bare_bench PRIVATE PkgConfig::BARE_ODE)
  target_compile_definitions(physics_bare_bench PRIVATE SLIDELAB_BARE_ODE)
endif()
if(SLIDELAB_WITH_MUJOCO)
  target_sources(physics_bare_bench PRIVATE bare/mujoco_bare_loop.cc)
  target_link_libraries(physics_bare_bench PRIVATE slidelab_mujoco_library)
  target_compile_definitions(physics_bare_bench PRIVATE SLIDELAB_BARE_MUJOCO)
endif()
if(SLIDELAB_WITH_DART)
  find_package(DART 6.12 REQUIRED COMPONENTS dart CONFIG)
  target_sources(physics_bare_bench PRIVATE bare/dart_bare_loop.cc)
  target_link_libraries(physics_bare_bench PRIVATE dart)
  target_compile_definitions(physics_bare_bench PRIVATE SLIDELAB_BARE_DART)
endif()
if(SLIDELAB_WITH_SIMBODY)
  # Compiled as the simbody adapter is (engines/simbody/CMakeLists.txt): C++17, since Simbody 3.7's
  # headers are ambiguous under C++20, and without NDEBUG, since Debian's library was built without it
  # and its headers change class layouts on it. Its own object library: the standard is per target.
  find_package(Simbody 3.7 REQUIRED CONFIG)
  add_library(physics_bare_simbody OBJECT bare/simbody_bare_loop.cc)
  target_link_libraries(physics_bare_simbody PRIVATE slidelab::engines slidelab::core SimTKsimbody SimTKmath SimTKcommon)
  set_target_properties(physics_bare_simbody PROPERTIES CXX_STANDARD 17)
  target_compile_options(physics_bare_simbody PRIVATE -UNDEBUG)
  target_link_libraries(physics_bare_bench PRIVATE physics_bare_simbody SimTKsimbody SimTKmath SimTKcommon)
  target_compile_definitions(physics_bare_bench PRIVATE SLIDELAB_BARE_SIMBODY)
endif()
# One iteration of each, as a test: every bare loop runs the adapter's model (the program exits 1 when
# a bare loop's last state is not the adapter's last row).
if(SLIDELAB_BUILD_TESTS)
  add_test(NAME physics_bare_loops_run_the_adapters_model
           COMMAND physics_bare_bench --benchmark_min_time=1e-9 --benchmark_format=console)
endif()

# The engine table of docs/engines.md: every registered engine on every agreement case, one table.
add_executable(engine_table engine_table.cc)
target_link_libraries(engine_table PRIVATE slidelab_linked_engines slidelab::engines slidelab::core fmt::fmt)
target_compile_definitions(engine_table PRIVATE SLIDELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(SLIDELAB_BUILD_TESTS)
  slidelab_add_test(engine_table_test ${PROJECT_SOURCE_DIR}/tests/bench/engine_table_test.cc)
  target_compile_definitions(engine_table_test PRIVATE ENGINE_TABLE_BINARY="$<TARGET_FILE:engine_table>")
  add_dependencies(engine_table_test engine_table)
endif()

add_executable(calibration_bench calibration_bench.cc bench_main.cc)
target_link_libraries(calibration_bench PRIVATE slidelab_linked_engines slidelab_cli_lib benchmark::benchmark)
target_compile_definitions(calibration_bench PRIVATE SLIDELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
