cmake_minimum_required(VERSION 3.25)
project(slidelab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra -Wpedantic)

option(SLIDELAB_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SLIDELAB_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SLIDELAB_WITH_PYTHON "Build the Python module slidelab (python/, docs/python.md)" ON)
option(SLIDELAB_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; docs/fuzzing.md, scripts/fuzz.sh)" OFF)

# The fuzz build instruments every library it links (coverage for libFuzzer, ASan, UBSan with no
# recovery, so undefined behaviour stops the run as a crash does): a build of its own (build-fuzz/).
if(SLIDELAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SLIDELAB_FUZZ needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: configure with "
                        "-DCMAKE_CXX_COMPILER=clang++ in a build folder of its own (scripts/fuzz.sh does)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

# The folders are the architecture (docs/architecture.md): core (one library per layer), engines
# (interface, native, physics, one folder per engine), render (off-screen frames and video), cli.
include(cmake/SlidelabLayer.cmake)
include(cmake/SlidelabEngineModule.cmake)
add_subdirectory(core)
add_subdirectory(engines)
add_subdirectory(render)
add_subdirectory(cli)

if(SLIDELAB_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(SLIDELAB_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(SLIDELAB_FUZZ)
  add_subdirectory(fuzz)
endif()
# After the tests: the module's pytest suite is one of them.
if(SLIDELAB_WITH_PYTHON)
  add_subdirectory(python)
endif()
