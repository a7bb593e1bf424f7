# Off-screen rendering: OSMesa (Mesa llvmpipe, no window, display or GPU) behind GlContext, the scene
# drawn from Results, PNG frames (libpng) and MP4 video (an ffmpeg process fed raw frames).
option(SLIDELAB_WITH_RENDER "Build the render library and the render verb (needs OSMesa and libpng)" ON)
if(NOT SLIDELAB_WITH_RENDER)
  return()
endif()

pkg_check_modules(OSMESA REQUIRED osmesa)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)

# OSMesa is not linked but opened by soname when the first context is made (osmesa_context.cc): it
# loads libLLVM, which would add ~0.1 s to the start of every slidelab process, verbs that draw
# nothing included. Its header is used at compile time; the soname is read from the library found.
find_library(OSMESA_LIBRARY NAMES OSMesa HINTS ${OSMESA_LIBRARY_DIRS} REQUIRED)
execute_process(COMMAND ${CMAKE_OBJDUMP} -p ${OSMESA_LIBRARY} OUTPUT_VARIABLE osmesa_dynamic RESULT_VARIABLE osmesa_dump)
if(osmesa_dump EQUAL 0 AND osmesa_dynamic MATCHES "SONAME +([^ \n]+)")
  set(OSMESA_SONAME ${CMAKE_MATCH_1})
else()
  set(OSMESA_SONAME libOSMesa.so.8)  # Debian 12's (libosmesa6)
endif()
add_library(slidelab_osmesa_header INTERFACE)
target_include_directories(slidelab_osmesa_header INTERFACE ${OSMESA_INCLUDE_DIRS})
target_compile_definitions(slidelab_osmesa_header INTERFACE SLIDELAB_OSMESA_SONAME="${OSMESA_SONAME}")

slidelab_layer(NAME render FOLDER render
  SOURCES animation.cc bitmap_font.cc body_pose.cc camera.cc frame_renderer.cc gl_api.cc osmesa_context.cc overlay.cc png_writer.cc render_job.cc rod_curve.cc scene_mesh.cc strip_chart.cc text_fit.cc video_encoder.cc yuv420.cc
  DEPENDS slidelab_model slidelab_signal fmt::fmt
  PRIVATE_DEPENDS slidelab_osmesa_header PkgConfig::LIBPNG ${CMAKE_DL_LIBS})
