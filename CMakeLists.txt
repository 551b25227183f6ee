cmake_minimum_required(VERSION 3.16)
project(stride VERSION 0.1.0 LANGUAGES CXX)

# Simbody 3.7's headers do not compile as C++20 (simbody-notes.md).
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

include(cmake/sanitizers.cmake)  # STRIDE_SANITIZE, STRIDE_FUZZ

option(STRIDE_BUILD_TESTS "Build the test suite" ON)
# Shared libraries, so that a plugin loaded at run time registers its element
# and objective types into the same registries as the stride command.
option(BUILD_SHARED_LIBS "Build stride's libraries as shared libraries" ON)
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)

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
add_subdirectory(app)         # the `stride` command

if(STRIDE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(STRIDE_FUZZ)
  add_subdirectory(fuzz)        # libFuzzer harnesses of the loaders (fuzz/README.md)
endif()
