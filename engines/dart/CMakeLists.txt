# The dart engine (issue 15): DART 6.12 (Debian libdart-dev). Its own switch, default OFF because
# libdart-dev pulls libboost-all-dev and openmpi (149 packages, 269 MB installed on Debian 12):
# scripts/setup.sh --with-dart installs it and passes -DSLIDELAB_WITH_DART=ON (README). When ON the
# library is required (a missing one fails the configure instead of dropping the engine); when OFF
# the folder builds its stub (no_factory.cc), which keeps the name and the engines.dart section.
#
# Only the component `dart` is linked: DART's own and FCL collision detectors. Debian's
# dart-collision-bullet is built on single-precision Bullet, whose symbols would clash with the
# double-precision Bullet of the bullet engine in the same process (docs/engines.md).
option(SLIDELAB_WITH_DART "Build the dart engine (DART 6.12; heavy: libboost-all-dev)" OFF)
if(NOT SLIDELAB_WITH_DART)
  slidelab_layer(NAME dart FOLDER engines/dart
    SOURCES dart_entry.cc dart_settings.cc no_factory.cc
    DEPENDS slidelab_physics)
  return()
endif()

find_package(DART 6.12 REQUIRED COMPONENTS dart CONFIG)
set(SLIDELAB_DART_VERSION_STRING ${DART_VERSION})
# The entry layer (entry, settings, factory: no dart headers) is linked into every program; the
# adapter is the module slidelab_engine_dart.so and the static slidelab_dart_adapter
# (cmake/SlidelabEngineModule.cmake).
slidelab_layer(NAME dart FOLDER engines/dart
  SOURCES dart_entry.cc dart_settings.cc factory.cc
  DEPENDS slidelab_physics)
slidelab_generated_header(slidelab_dart ${CMAKE_CURRENT_SOURCE_DIR}/dart_config.h.in engines/dart/dart_config.h)
slidelab_engine_adapter(NAME dart
  SOURCES dart_world.cc dart_engine.cc dart_module.cc
  LIBRARIES dart)
