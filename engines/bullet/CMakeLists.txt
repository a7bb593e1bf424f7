# The bullet engine (issue 3): Bullet 3 in double precision only. Its own switch: when ON the library is
# required (a missing one fails the configure instead of dropping the engine); when OFF the folder
# builds its stub (no_factory.cc), which keeps the name and the engines.bullet section, so a scenario
# file loads in every build and --engines bullet says why it cannot run.
option(SLIDELAB_WITH_BULLET "Build the bullet engine (Bullet 3, double precision)" ON)
if(NOT SLIDELAB_WITH_BULLET)
  slidelab_layer(NAME bullet FOLDER engines/bullet
    SOURCES bullet_entry.cc bullet_settings.cc no_factory.cc
    DEPENDS slidelab_physics)
  return()
endif()

pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64>=3.24)
if(NOT BULLET_CFLAGS MATCHES "BT_USE_DOUBLE_PRECISION")
  message(FATAL_ERROR "bullet-float64 does not define BT_USE_DOUBLE_PRECISION (cflags: ${BULLET_CFLAGS})")
endif()

# The entry layer (entry, settings, factory: no bullet headers) is linked into every program; the
# adapter is the module slidelab_engine_bullet.so and the static slidelab_bullet_adapter
# (cmake/SlidelabEngineModule.cmake).
slidelab_layer(NAME bullet FOLDER engines/bullet
  SOURCES bullet_entry.cc bullet_settings.cc factory.cc
  DEPENDS slidelab_physics)
slidelab_generated_header(slidelab_bullet ${CMAKE_CURRENT_SOURCE_DIR}/bullet_config.h.in engines/bullet/bullet_config.h)
slidelab_engine_adapter(NAME bullet
  SOURCES bullet_world.cc bullet_engine.cc bullet_module.cc
  LIBRARIES PkgConfig::BULLET)
