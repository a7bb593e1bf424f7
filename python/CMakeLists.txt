# The Python module `import slidelab` (docs/python.md): the pybind11 extension slidelab._slidelab, which
# calls the same functions as the slidelab command (it links cli_lib, the top layer), and the small
# pure-Python package around it (DataFrames, the type stub). Built for Debian's python3, never the first
# python3 on PATH: the package lands in build/python/slidelab, so PYTHONPATH=build/python imports it.
if(NOT DEFINED Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is built for (Debian's)")
endif()
find_package(Python3 3.11 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

# The layers' static libraries go into the extension, a shared object, so they are compiled
# position-independent (the executables are not changed); -fno-semantic-interposition keeps GCC
# inlining across the project's own functions as it does in an executable.
function(slidelab_position_independent target)
  get_target_property(aliased ${target} ALIASED_TARGET)
  if(aliased)
    set(target ${aliased})
  endif()
  get_property(done GLOBAL PROPERTY slidelab_pic_done)
  if(${target} IN_LIST done)
    return()
  endif()
  set_property(GLOBAL APPEND PROPERTY slidelab_pic_done ${target})
  get_target_property(type ${target} TYPE)
  set(links "")
  if(type STREQUAL "STATIC_LIBRARY")
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_compile_options(${target} PRIVATE -fno-semantic-interposition)
    get_target_property(links ${target} LINK_LIBRARIES)
  endif()
  get_target_property(interface_links ${target} INTERFACE_LINK_LIBRARIES)
  foreach(link ${links} ${interface_links})
    if(TARGET ${link} AND link MATCHES "^slidelab")
      slidelab_position_independent(${link})
    endif()
  endforeach()
endfunction()
slidelab_position_independent(slidelab_cli_lib)

set(package_dir ${CMAKE_BINARY_DIR}/python/slidelab)
pybind11_add_module(slidelab_python MODULE NO_EXTRAS  # no LTO: the layers are not LTO objects, and it tripled the link time
 
  src/module.cc src/scenario_binding.cc src/result_binding.cc src/batch_binding.cc src/verb_binding.cc)
# The adapters linked in (engines/linked_engines.cc): Python opens this extension RTLD_LOCAL, so an
# engine module could not resolve slidelab's symbols against it.
target_link_libraries(slidelab_python PRIVATE slidelab_cli_lib slidelab_linked_engines)
set_target_properties(slidelab_python PROPERTIES OUTPUT_NAME _slidelab LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The pure-Python part is copied beside the extension at every build, so the build tree is the package.
set(python_files __init__.py __init__.pyi py.typed)
foreach(file ${python_files})
  add_custom_command(OUTPUT ${package_dir}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/slidelab/${file} ${package_dir}/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/slidelab/${file})
  list(APPEND python_outputs ${package_dir}/${file})
endforeach()
add_custom_target(slidelab_python_package ALL DEPENDS ${python_outputs})
add_dependencies(slidelab_python slidelab_python_package)

if(SLIDELAB_BUILD_TESTS)
  # The pytest suite (python/tests), one ctest test per file so that ctest -j runs them side by side,
  # with the build's package and command.
  file(GLOB test_files RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file ${test_files})
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python_${test_name}
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/${test_file}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python_${test_name} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SLIDELAB_BINARY=$<TARGET_FILE:slidelab>;PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg"
      TIMEOUT 900)
  endforeach()
endif()
