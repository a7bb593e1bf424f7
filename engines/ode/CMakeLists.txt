# The ode engine (issue 4): ODE 0.16 in double precision. Its own switch: when ON the library is
# required (a missing one fails the configure instead of dropping the engine); when OFF the folder
# builds its stub (no_factory.cc), which keeps the name and the engines.ode section, so a scenario
# file loads in every build and --engines ode says why it cannot run.
option(SLIDELAB_WITH_ODE "Build the ode engine (ODE 0.16, double precision)" ON)
if(NOT SLIDELAB_WITH_ODE)
  slidelab_layer(NAME ode FOLDER engines/ode
    SOURCES ode_entry.cc ode_settings.cc no_factory.cc
    DEPENDS slidelab_physics)
  return()
endif()

pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode>=0.16)
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "${ODE_CFLAGS}")
set(CMAKE_REQUIRED_INCLUDES "${ODE_INCLUDE_DIRS}")
check_cxx_source_compiles("#include <ode/ode.h>
#ifndef dDOUBLE
#error single precision
#endif
int main() { return 0; }" SLIDELAB_ODE_IS_DOUBLE)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_INCLUDES)
if(NOT SLIDELAB_ODE_IS_DOUBLE)
  message(FATAL_ERROR "ODE is not built in double precision (dDOUBLE is not defined by <ode/ode.h>)")
endif()

# The entry layer (entry, settings, factory: no ode headers) is linked into every program; the
# adapter is the module slidelab_engine_ode.so and the static slidelab_ode_adapter
# (cmake/SlidelabEngineModule.cmake).
slidelab_layer(NAME ode FOLDER engines/ode
  SOURCES ode_entry.cc ode_settings.cc factory.cc
  DEPENDS slidelab_physics)
slidelab_generated_header(slidelab_ode ${CMAKE_CURRENT_SOURCE_DIR}/ode_config.h.in engines/ode/ode_config.h)
slidelab_engine_adapter(NAME ode
  SOURCES ode_runtime.cc ode_world.cc ode_engine.cc ode_module.cc
  LIBRARIES PkgConfig::ODE)
