# A physics engine's adapter (the sources that include the engine's library), compiled once and used
# two ways (docs/engines.md, "Engine modules"):
#
#   slidelab_engine_<NAME>   a shared MODULE, build/slidelab_engine_<NAME>.so beside the slidelab
#                            executable, which opens it the first time the engine is made
#                            (engines/api/engine_module.h). It links the engine's libraries only: its
#                            references to slidelab's own code (physics layer, model, base, the
#                            engine's settings) resolve to the executable, which exports them
#                            (cli/CMakeLists.txt), so every global and exception type exists once.
#   slidelab_<NAME>_adapter  a static library of the same objects, for the programs that link the
#                            adapter directly (tests, benchmarks, the Python module:
#                            engines/linked_engines.cc).
#
#   slidelab_engine_adapter(NAME bullet SOURCES bullet_world.cc bullet_engine.cc bullet_module.cc
#                           LIBRARIES PkgConfig::BULLET)
#
# SOURCES are relative to engines/<NAME>; the entry layer slidelab_<NAME> (entry, settings, factory)
# must exist. The objects are position-independent (a module needs it) and compiled as the Python
# build compiles every layer (-fno-semantic-interposition), so they are the same objects in both.
function(slidelab_engine_adapter)
  cmake_parse_arguments(ADAPTER "" "NAME" "SOURCES;LIBRARIES" ${ARGN})
  set(entry slidelab_${ADAPTER_NAME})
  set(objects slidelab_${ADAPTER_NAME}_adapter_objects)
  list(TRANSFORM ADAPTER_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/engines/${ADAPTER_NAME}/)
  add_library(${objects} OBJECT ${ADAPTER_SOURCES})
  set_target_properties(${objects} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${objects} PRIVATE -fno-semantic-interposition)
  # Compile-time only: an object library's links give its sources the headers, never a link step.
  target_link_libraries(${objects} PRIVATE ${entry} ${ADAPTER_LIBRARIES})

  add_library(slidelab_${ADAPTER_NAME}_adapter STATIC $<TARGET_OBJECTS:${objects}>)
  target_link_libraries(slidelab_${ADAPTER_NAME}_adapter PUBLIC ${entry} PRIVATE ${ADAPTER_LIBRARIES})

  set(module slidelab_engine_${ADAPTER_NAME})
  add_library(${module} MODULE $<TARGET_OBJECTS:${objects}>)
  target_link_libraries(${module} PRIVATE ${ADAPTER_LIBRARIES})
  set_target_properties(${module} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  set_property(GLOBAL APPEND PROPERTY SLIDELAB_ENGINE_MODULES ${module})
  set_property(GLOBAL APPEND PROPERTY SLIDELAB_ENGINE_ADAPTERS slidelab_${ADAPTER_NAME}_adapter)
endfunction()
