# The engines: the interface and registry (api), the native formulations, the engine-neutral physics
# layer, one folder per physics engine, and the registry's list of built-in engines (this folder).
# Each is a layer (cmake/SlidelabLayer.cmake): a physics engine sees api, physics and core's model,
# never another engine.
slidelab_layer(NAME engine_api FOLDER engines/api
  SOURCES engine.cc engine_registry.cc engine_module.cc plot_style.cc
  DEPENDS slidelab_model slidelab_compare
  PRIVATE_DEPENDS ${CMAKE_DL_LIBS})

slidelab_layer(NAME native FOLDER engines/native
  SOURCES native_problem.cc newmark_engine.cc sampled_rows.cc slammer_newmark.cc
          slammer_flexible_result.cc decoupled_engine.cc coupled_engine.cc native_engines.cc
  DEPENDS slidelab_engine_api slidelab_solver slidelab_slammer fmt::fmt)

add_subdirectory(physics)

# One folder per physics engine (docs/adding-an-engine.md): each holds its option SLIDELAB_WITH_<NAME>
# and builds the engine, or its stub when the option is OFF, as the layer slidelab_<folder>. The
# tests learn which were compiled from SLIDELAB_COMPILED_PHYSICS_ENGINES.
set(physics_engines bullet ode mujoco dart simbody)
set(builtin_engines slidelab_native)
set(compiled_physics_engines "")
foreach(engine IN LISTS physics_engines)
  add_subdirectory(${engine})
  list(APPEND builtin_engines slidelab_${engine})
  set_property(GLOBAL APPEND PROPERTY SLIDELAB_ENGINE_ENTRY_LAYERS slidelab_${engine})  # cli/CMakeLists.txt
  string(TOUPPER ${engine} upper)
  if(SLIDELAB_WITH_${upper})
    list(APPEND compiled_physics_engines ${engine})
  endif()
endforeach()
set(SLIDELAB_COMPILED_PHYSICS_ENGINES ${compiled_physics_engines} PARENT_SCOPE)

# The compiled adapters linked into a program that links this object library (tests, benchmarks,
# the Python module), so that program opens no engine module. An object library: its one object,
# which registers the adapters before main, is always linked, not dropped as an unused archive member.
add_library(slidelab_linked_engines OBJECT linked_engines.cc)
set_target_properties(slidelab_linked_engines PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(slidelab_linked_engines PUBLIC slidelab_engine_api)
foreach(engine IN LISTS compiled_physics_engines)
  string(TOUPPER ${engine} upper)
  target_link_libraries(slidelab_linked_engines PUBLIC slidelab_${engine}_adapter)
  target_compile_definitions(slidelab_linked_engines PRIVATE SLIDELAB_LINKED_${upper})
endforeach()

# The registry's list of engines: sees every engine folder's factory.h (a stub's too).
set(stage ${CMAKE_BINARY_DIR}/layers/engines)
file(MAKE_DIRECTORY ${stage})
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/engines ${stage}/engines SYMBOLIC)
add_library(slidelab_engines builtin_engines.cc)
add_library(slidelab::engines ALIAS slidelab_engines)
target_include_directories(slidelab_engines PUBLIC ${stage})
target_link_libraries(slidelab_engines PUBLIC slidelab_engine_api slidelab_compare ${builtin_engines})
