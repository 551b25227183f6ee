# stride_stability: dynamic stability of a periodic gait. A model-independent
# part (return maps, finite-difference Jacobian, Floquet multipliers, a small
# parallel-for) and the runner's heel-strike section, step map and the
# `stride stability` job.
add_library(stride_stability
  parallel.cpp
  return_map.cpp
  floquet.cpp
  runner_section.cpp
  runner_step_map.cpp
  stability_job.cpp
)
target_include_directories(stride_stability
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(stride_stability PUBLIC stride_simulate Threads::Threads PRIVATE Eigen3::Eigen)

# The figure script, compiled in so that the command works from any folder.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plot_stability.py)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/plot_stability.py STRIDE_PLOT_SCRIPT)
configure_file(plot_script.h.in ${PROJECT_BINARY_DIR}/generated/stability/plot_script.h @ONLY)
