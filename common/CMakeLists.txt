add_library(stride_common
  input_error.cpp
  config.cpp
  table.cpp
  atomic_file.cpp
  reference_data.cpp
  plugins.cpp
  bound.cpp
  option_parser.cpp
  run_directory.cpp
)
target_include_directories(stride_common PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(stride_common PUBLIC yaml-cpp PRIVATE ${CMAKE_DL_LIBS})
# What every user of stride's headers needs, carried by every stride target:
# C++17 (Simbody 3.7's headers fail as C++20) and, for the installed targets,
# no NDEBUG (Debian's Simbody is built without it, and State's layout depends
# on it; docs/simbody-notes.md). -UNDEBUG comes after the build type's -DNDEBUG on
# the compiler's command line, so it wins in any consumer's directory scope.
# (The build tree strips -DNDEBUG itself, see the top-level CMakeLists.txt.)
target_compile_features(stride_common PUBLIC cxx_std_17)
target_compile_options(stride_common PUBLIC $<INSTALL_INTERFACE:-UNDEBUG>)
