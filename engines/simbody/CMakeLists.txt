# The simbody engine (issue 15): Simbody 3.7 (Debian libsimbody-dev). Its own switch: when ON the
# library is required (a missing one fails the configure instead of dropping the engine); when OFF the
# folder builds its stub (no_factory.cc), which keeps the name and the engines.simbody section, so a
# scenario file loads in every build and --engines simbody says why it cannot run.
option(SLIDELAB_WITH_SIMBODY "Build the simbody engine (Simbody 3.7)" ON)
if(NOT SLIDELAB_WITH_SIMBODY)
  slidelab_layer(NAME simbody FOLDER engines/simbody
    SOURCES simbody_entry.cc simbody_settings.cc no_factory.cc
    DEPENDS slidelab_physics)
  return()
endif()

find_package(Simbody 3.7 REQUIRED CONFIG)
set(SIMBODY_VERSION ${Simbody_VERSION})
# The entry layer (entry, settings, factory: no simbody headers) is linked into every program; the
# adapter is the module slidelab_engine_simbody.so and the static slidelab_simbody_adapter
# (cmake/SlidelabEngineModule.cmake).
slidelab_layer(NAME simbody FOLDER engines/simbody
  SOURCES simbody_entry.cc simbody_settings.cc factory.cc
  DEPENDS slidelab_physics)
slidelab_generated_header(slidelab_simbody ${CMAKE_CURRENT_SOURCE_DIR}/simbody_config.h.in engines/simbody/simbody_config.h)
slidelab_engine_adapter(NAME simbody
  SOURCES simbody_world.cc simbody_engine.cc simbody_module.cc
  LIBRARIES SimTKsimbody SimTKmath SimTKcommon)
# Simbody 3.7's headers declare comparison operators that C++20's reversed candidates make ambiguous
# (GCC 12: "ambiguous overload for operator=="), so this one layer and its adapter are compiled as C++17; nothing in its
# own headers includes Simbody's.
set_target_properties(slidelab_simbody slidelab_simbody_adapter_objects PROPERTIES CXX_STANDARD 17)
# Debian's Simbody 3.7 was built without NDEBUG, and its headers change class layouts on it
# (SimTKcommon/internal/StateImpl.h: CacheEntryInfo's debug version fields): compiled with NDEBUG, as a
# Release build is, this layer's inline State code reads those objects wrongly (measured: a segfault
# in realizeTopology). So the layer and its adapter are compiled without it, as the library was.
target_compile_options(slidelab_simbody PRIVATE -UNDEBUG)
target_compile_options(slidelab_simbody_adapter_objects PRIVATE -UNDEBUG)
