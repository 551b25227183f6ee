add_executable(stride main.cpp bench.cpp version.cpp)
target_link_libraries(stride PRIVATE stride_optimize stride_stability stride_simulate stride_model stride_common
  NLopt::nlopt_cxx Threads::Threads)
# `stride bench` finds the shipped running solution here when run outside the source tree.
target_compile_definitions(stride PRIVATE STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  STRIDE_VERSION="${PROJECT_VERSION}" STRIDE_YAML_CPP_VERSION="${yaml-cpp_VERSION}")
