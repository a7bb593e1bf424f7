# The ode engine (issue 4): ODE 0.16 in double precision. Included when SLIDELAB_WITH_ODE is ON, and then
# the library is required: a missing one fails the configure instead of dropping the engine.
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
configure_file(ode_config.h.in ${CMAKE_BINARY_DIR}/generated/engines/ode/ode_config.h @ONLY)

add_library(slidelab_ode
  ode_settings.cc
  ode_runtime.cc
  ode_world.cc
  ode_engine.cc
  factory.cc
)
add_library(slidelab::ode ALIAS slidelab_ode)
target_link_libraries(slidelab_ode PUBLIC slidelab::physics PRIVATE PkgConfig::ODE)
