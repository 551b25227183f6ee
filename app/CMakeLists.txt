add_executable(stride main.cpp bench.cpp)
target_link_libraries(stride PRIVATE stride_collocation stride_optimize stride_stability stride_simulate stride_model stride_common
  Threads::Threads)
# `stride bench` finds the shipped running solution here when run outside the source tree.
target_compile_definitions(stride PRIVATE STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
