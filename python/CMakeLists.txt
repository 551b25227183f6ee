# The Python package `stride` (docs/python.md): python/stride/*.py and the
# pybind11 extension stride._core, built into ${PROJECT_BINARY_DIR}/python so
# that PYTHONPATH=build/python imports it from the build tree.
pybind11_add_module(stride_python MODULE NO_EXTRAS
  src/module.cpp src/convert.cpp src/model_bindings.cpp src/simulate_bindings.cpp
  src/stepper.cpp src/python_term.cpp src/optimize_bindings.cpp src/files_bindings.cpp)
target_include_directories(stride_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(stride_python PRIVATE stride_optimize stride_simulate stride_model stride_common)
set(STRIDE_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python/stride)
# Default visibility (pybind11's preset is hidden): the registries of
# common/registry.h are static locals of inline templates, and the Python cost
# term must register into the same instance as libstride_optimize's.
set_target_properties(stride_python PROPERTIES
  CXX_VISIBILITY_PRESET default VISIBILITY_INLINES_HIDDEN OFF
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${STRIDE_PYTHON_BUILD_DIR})

# The pure-Python files, copied next to the extension at build time.
file(GLOB STRIDE_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stride/*.py)
set(copied)
foreach(src ${STRIDE_PYTHON_SOURCES})
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${STRIDE_PYTHON_BUILD_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${STRIDE_PYTHON_BUILD_DIR}/${name}
    DEPENDS ${src})
  list(APPEND copied ${STRIDE_PYTHON_BUILD_DIR}/${name})
endforeach()
add_custom_target(stride_python_files ALL DEPENDS ${copied})
add_dependencies(stride_python stride_python_files)

# Installed where Debian's python3 looks: /usr/lib/python3/dist-packages for
# the prefix /usr, lib/python3.X/dist-packages for any other (/usr/local/...
# is on Debian's sys.path; another prefix needs PYTHONPATH).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(default_dir lib/python3/dist-packages)
else()
  set(default_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
endif()
set(STRIDE_PYTHON_INSTALL_DIR ${default_dir} CACHE STRING "Where `stride` (the Python package) is installed, under the prefix")
file(RELATIVE_PATH to_libs ${CMAKE_INSTALL_PREFIX}/${STRIDE_PYTHON_INSTALL_DIR}/stride
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
set_target_properties(stride_python PROPERTIES INSTALL_RPATH "$ORIGIN/${to_libs}")
install(TARGETS stride_python LIBRARY DESTINATION ${STRIDE_PYTHON_INSTALL_DIR}/stride)
install(FILES ${STRIDE_PYTHON_SOURCES} DESTINATION ${STRIDE_PYTHON_INSTALL_DIR}/stride)

# pytest under ctest, with the interpreter the module was built for.
if(STRIDE_BUILD_TESTS)
  foreach(t model simulate errors stepper optimize examples)
    add_test(NAME python_${t}
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${t}.py
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python_${t} PROPERTIES TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;STRIDE_EXE=$<TARGET_FILE:stride>;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
