add_library(slidelab_engines
  engine.cc
  engine_registry.cc
  builtin_engines.cc
  native/native_problem.cc
  native/equivalent_motion.cc
  native/newmark_engine.cc
  native/decoupled_engine.cc
  native/coupled_engine.cc
  native/native_engines.cc
  bullet/no_factory.cc
  ode/no_factory.cc
)
add_library(slidelab::engines ALIAS slidelab_engines)
target_link_libraries(slidelab_engines PUBLIC slidelab::core)
