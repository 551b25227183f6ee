cmake_minimum_required(VERSION 3.16)
project(stride VERSION 0.1.0 LANGUAGES CXX)

# Simbody 3.7's headers do not compile as C++20 (docs/simbody-notes.md).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Debian's libSimTK* is built without NDEBUG and StateImpl.h has members under
# #ifndef NDEBUG: a TU that includes Simbody with NDEBUG segfaults in
# realizeTopology. Strip it from every configuration.
foreach(cfg RELEASE RELWITHDEBINFO MINSIZEREL)
  string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_${cfg} "${CMAKE_CXX_FLAGS_${cfg}}")
  string(REPLACE "-O3" "-O2" CMAKE_CXX_FLAGS_${cfg} "${CMAKE_CXX_FLAGS_${cfg}}")
endforeach()

find_package(Simbody 3.7 REQUIRED CONFIG)
find_package(NLopt 2.7 REQUIRED CONFIG NAMES nlopt_cxx CONFIGS NLoptConfig.cmake)
find_package(yaml-cpp 0.7 REQUIRED CONFIG)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
# Optional: distributed optimization over MPI (optimize/mpi_job.h); MPI's C
# API from C++, without the deprecated C++ bindings.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI COMPONENTS CXX)

include(cmake/sanitizers.cmake)  # STRIDE_SANITIZE, STRIDE_FUZZ

option(STRIDE_BUILD_TESTS "Build the test suite" ON)
# Shared libraries, so that a plugin loaded at run time registers its element
# and objective types into the same registries as the stride command. The
# built-in element types register themselves the same way, from static
# initializers in stride_model (musclemodel/, contact/, passive/); a static
# build would need that library linked whole (--whole-archive), or a model
# file fails with "unknown type".
option(BUILD_SHARED_LIBS "Build stride's libraries as shared libraries" ON)
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)
# Installed: bin/stride finds lib/, the libraries find each other; any prefix.
include(GNUInstallDirs)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN")

# Every module is a library of its own with one job; data flows
# model file -> System -> simulation -> measures -> objective -> optimizer.
add_subdirectory(common)      # errors, YAML access with file/line/key, registries, files
add_subdirectory(model)       # model file -> Simbody System (defines stride_model)
add_subdirectory(musclemodel) # Hill muscle: curves, energetics, Simbody element
add_subdirectory(contact)     # foot-ground contact law and element
add_subdirectory(passive)     # passive joint torques, damping, MTP spring, arm swing
add_subdirectory(analysis)    # measures of a simulated stride (plain functions)
add_subdirectory(simulate)    # controls -> one step -> stride -> measures -> files
add_subdirectory(optimize)    # problems, objectives, penalties, optimizers, evaluators
add_subdirectory(collocation) # the one-step problem by direct collocation with IPOPT
add_subdirectory(stability)   # step-to-step map, Floquet multipliers, return maps
add_subdirectory(opensim_export) # a run as OpenSim 4.x model, motion and external loads
add_subdirectory(app)         # the `stride` command


# --- install: libraries, headers, the `stride` command, the shipped models and
# the CMake package (find_package(stride); docs/extending.md) ---
# stride::stride links every library; stride::stride_<module> one of them.
add_library(stride_libraries INTERFACE)
set_target_properties(stride_libraries PROPERTIES EXPORT_NAME stride)
target_link_libraries(stride_libraries INTERFACE stride_collocation stride_optimize stride_optimizers stride_stability
  stride_simulate stride_analysis stride_model stride_muscle_physics stride_contact_physics stride_passive_physics
  stride_common)
set_target_properties(stride PROPERTIES EXPORT_NAME cli)  # stride::cli, the command

set(STRIDE_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/stride)
set(STRIDE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/stride)
set(STRIDE_INSTALL_MODELDIR ${CMAKE_INSTALL_DATADIR}/stride/models)
install(TARGETS stride_common stride_model stride_muscle_physics stride_contact_physics
                stride_passive_physics stride_analysis stride_simulate stride_optimizers
                stride_optimize stride_collocation stride_stability stride_opensim_export stride_libraries stride
  EXPORT strideTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${STRIDE_INSTALL_INCLUDEDIR})
# Headers keep their module folders under include/stride, so that
# `#include "model/build_context.h"` reads the same in and out of the tree.
foreach(module common model musclemodel contact passive analysis simulate optimize collocation stability)
  install(DIRECTORY ${module}/ DESTINATION ${STRIDE_INSTALL_INCLUDEDIR}/${module}
          FILES_MATCHING PATTERN "*.h" PATTERN "objectives" EXCLUDE)
endforeach()
install(DIRECTORY models/ DESTINATION ${STRIDE_INSTALL_MODELDIR} FILES_MATCHING PATTERN "*.yaml")
# What the installed command reads besides its libraries (app/shared_files.h
# finds them at <prefix>/share/stride): the animation and figure scripts and
# the reference data and muscle geometry.
install(PROGRAMS scripts/animate_run.py studies/plot_study.py DESTINATION ${CMAKE_INSTALL_DATADIR}/stride/scripts)
install(DIRECTORY studies/stride_plots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/stride/scripts/stride_plots FILES_MATCHING PATTERN "*.py")
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/stride/data)
install(EXPORT strideTargets NAMESPACE stride:: DESTINATION ${STRIDE_INSTALL_CMAKEDIR})
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/strideConfig.cmake.in
  ${PROJECT_BINARY_DIR}/strideConfig.cmake
  INSTALL_DESTINATION ${STRIDE_INSTALL_CMAKEDIR}
  PATH_VARS STRIDE_INSTALL_MODELDIR STRIDE_INSTALL_INCLUDEDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/strideConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/strideConfig.cmake ${PROJECT_BINARY_DIR}/strideConfigVersion.cmake
  DESTINATION ${STRIDE_INSTALL_CMAKEDIR})

if(STRIDE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(STRIDE_FUZZ)
  add_subdirectory(fuzz)        # libFuzzer harnesses of the loaders (fuzz/README.md)
endif()

# The Python package `stride` (pybind11; docs/python.md). On when Debian's
# pybind11 and python3 are found; off in sanitized and fuzzing builds (an
# instrumented extension would need the sanitizer runtime preloaded into python3).
if(STRIDE_SANITIZE OR STRIDE_FUZZ)
  set(python_default OFF)
else()
  set(python_default ON)
endif()
option(STRIDE_PYTHON "Build the Python module `stride` (needs pybind11)" ${python_default})
if(STRIDE_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)  # Debian's, where python3-numpy is (not a pyenv one)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    add_subdirectory(python)    # the Python module: models, simulations, stepping, optimization, results
  else()
    message(STATUS "stride: the Python module is not built (pybind11-dev and python3-dev not found)")
  endif()
endif()
