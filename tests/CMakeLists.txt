include(GoogleTest)

# One test program per source file, in folders mirroring the source tree. Tests sit above every
# layer: they may include any header, and tests/support/ for their helpers.
function(slidelab_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE slidelab_linked_engines slidelab::engines slidelab::core GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SLIDELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SLIDELAB_BINARY="$<TARGET_FILE:slidelab>")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(engines)
add_subdirectory(cli)
add_subdirectory(agreement)
add_subdirectory(render)
add_subdirectory(layers)
add_subdirectory(docs)
add_subdirectory(faults)
