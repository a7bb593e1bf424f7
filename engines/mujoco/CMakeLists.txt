# The mujoco engine (issue 15): MuJoCo 2.2 (Debian libmujoco-dev, double precision mjtNum). Its own
# switch: when ON the library is required (a missing one fails the configure instead of dropping the
# engine); when OFF the folder builds its stub (no_factory.cc), which keeps the name and the
# engines.mujoco section, so a scenario file loads in every build and --engines mujoco says why it
# cannot run.
option(SLIDELAB_WITH_MUJOCO "Build the mujoco engine (MuJoCo 2.2, double precision)" ON)
if(NOT SLIDELAB_WITH_MUJOCO)
  slidelab_layer(NAME mujoco FOLDER engines/mujoco
    SOURCES mujoco_entry.cc mujoco_settings.cc no_factory.cc
    DEPENDS slidelab_physics)
  return()
endif()

# The version from MuJoCo's CMake package; the library and header found directly, because Debian's
# imported target mujoco::mujoco names /usr/include/libqhull_r/, which only libqhull-dev installs
# (MuJoCo's public headers do not include it).
find_package(mujoco 2.2 REQUIRED CONFIG)
set(MUJOCO_VERSION ${mujoco_VERSION})
find_library(MUJOCO_LIBRARY NAMES mujoco REQUIRED)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
add_library(slidelab_mujoco_library INTERFACE)
target_include_directories(slidelab_mujoco_library INTERFACE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(slidelab_mujoco_library INTERFACE ${MUJOCO_LIBRARY})

# The entry layer (entry, settings, factory: no mujoco headers) is linked into every program; the
# adapter is the module slidelab_engine_mujoco.so and the static slidelab_mujoco_adapter
# (cmake/SlidelabEngineModule.cmake).
slidelab_layer(NAME mujoco FOLDER engines/mujoco
  SOURCES mujoco_entry.cc mujoco_settings.cc factory.cc
  DEPENDS slidelab_physics)
slidelab_generated_header(slidelab_mujoco ${CMAKE_CURRENT_SOURCE_DIR}/mujoco_config.h.in engines/mujoco/mujoco_config.h)
slidelab_engine_adapter(NAME mujoco
  SOURCES mujoco_runtime.cc mujoco_world.cc mujoco_engine.cc mujoco_module.cc
  LIBRARIES slidelab_mujoco_library)
