# The bullet engine (issue 3): Bullet 3 in double precision only. Included when SLIDELAB_WITH_BULLET is ON,
# and then the library is required: a missing one fails the configure instead of dropping the engine.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64>=3.24)
if(NOT BULLET_CFLAGS MATCHES "BT_USE_DOUBLE_PRECISION")
  message(FATAL_ERROR "bullet-float64 does not define BT_USE_DOUBLE_PRECISION (cflags: ${BULLET_CFLAGS})")
endif()
configure_file(bullet_config.h.in ${CMAKE_BINARY_DIR}/generated/engines/bullet/bullet_config.h @ONLY)

add_library(slidelab_bullet
  bullet_settings.cc
  bullet_world.cc
  bullet_engine.cc
  factory.cc
)
add_library(slidelab::bullet ALIAS slidelab_bullet)
target_link_libraries(slidelab_bullet PUBLIC slidelab::physics PRIVATE PkgConfig::BULLET)
