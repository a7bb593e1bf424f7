# Optional physics engines: each an option; when ON its library is required (never a silent skip), and
# its factory.cc registers the adapter; when OFF no_factory.cc registers a stub that says so by name.
option(SLIDELAB_WITH_BULLET "Build the bullet engine (Bullet 3, double precision)" ON)
option(SLIDELAB_WITH_ODE "Build the ode engine (ODE 0.16, double precision)" ON)

add_subdirectory(physics)

add_library(slidelab_engines
  engine.cc
  engine_registry.cc
  builtin_engines.cc
  native/native_problem.cc
  native/equivalent_motion.cc
  native/newmark_engine.cc
  native/sampled_rows.cc
  native/slammer_newmark.cc
  native/slammer_flexible.cc
  native/decoupled_engine.cc
  native/coupled_engine.cc
  native/native_engines.cc
)
add_library(slidelab::engines ALIAS slidelab_engines)
target_link_libraries(slidelab_engines PUBLIC slidelab::core slidelab::physics)

if(SLIDELAB_WITH_BULLET)
  add_subdirectory(bullet)
  target_link_libraries(slidelab_engines PUBLIC slidelab::bullet)
else()
  target_sources(slidelab_engines PRIVATE bullet/no_factory.cc)
endif()
if(SLIDELAB_WITH_ODE)
  add_subdirectory(ode)
  target_link_libraries(slidelab_engines PUBLIC slidelab::ode)
else()
  target_sources(slidelab_engines PRIVATE ode/no_factory.cc)
endif()
