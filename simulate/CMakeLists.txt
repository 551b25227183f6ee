add_library(stride_simulate
  solution.cpp
  settings.cpp
  setting_bounds.cpp
  step.cpp
  ros2_integrator.cpp
  w_method.cpp
  stride.cpp
  measures.cpp
  output_files.cpp
  stride_motion.cpp
  run.cpp
  compare.cpp
  momentum_balance.cpp
)
target_include_directories(stride_simulate PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(stride_simulate PUBLIC stride_model stride_analysis stride_common
)
