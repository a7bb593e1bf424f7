# libFuzzer targets, one per reader (docs/fuzzing.md): built only with SLIDELAB_FUZZ (clang, every
# library instrumented by the top-level CMakeLists) and run by scripts/fuzz.sh with the seed corpora
# of corpus/<target>/ and the dictionaries of dict/.
add_library(slidelab_fuzz_input STATIC fuzz_input.cc)
target_include_directories(slidelab_fuzz_input PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

set(SLIDELAB_FUZZ_TARGETS "" CACHE INTERNAL "")
function(slidelab_fuzz_target name source)
  cmake_parse_arguments(FUZZ "" "" "LIBRARIES;DEFINITIONS" ${ARGN})
  add_executable(fuzz_${name} ${source})
  target_link_libraries(fuzz_${name} PRIVATE slidelab_fuzz_input ${FUZZ_LIBRARIES})
  target_compile_definitions(fuzz_${name} PRIVATE ${FUZZ_DEFINITIONS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  set(SLIDELAB_FUZZ_TARGETS ${SLIDELAB_FUZZ_TARGETS} fuzz_${name} CACHE INTERNAL "")
endfunction()

slidelab_fuzz_target(scenario scenario_fuzz.cc LIBRARIES slidelab_io slidelab_engines)
foreach(format column time-series at2 csv knet cosmos)
  string(REPLACE "-" "_" name ${format})
  slidelab_fuzz_target(record_${name} record_fuzz.cc LIBRARIES slidelab_io slidelab_engines
                       DEFINITIONS SLIDELAB_FUZZ_RECORD_FORMAT="${format}")
endforeach()
slidelab_fuzz_target(lab_recording lab_recording_fuzz.cc LIBRARIES slidelab_lab)
# The manifest reader alone, not the whole command (cli_lib): its one source, seen as cli_lib sees it.
slidelab_fuzz_target(manifest manifest_fuzz.cc LIBRARIES slidelab_io slidelab_engines)
target_sources(fuzz_manifest PRIVATE ${PROJECT_SOURCE_DIR}/cli/batch/batch_manifest.cc)
target_include_directories(fuzz_manifest PRIVATE ${CMAKE_BINARY_DIR}/layers/cli_lib)
slidelab_fuzz_target(result result_fuzz.cc LIBRARIES slidelab_io slidelab_engines)

# Every target, for scripts/fuzz.sh: cmake --build build-fuzz --target fuzz
add_custom_target(fuzz DEPENDS ${SLIDELAB_FUZZ_TARGETS})
