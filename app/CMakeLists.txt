add_executable(stride main.cpp bench.cpp version.cpp gradient_check.cpp export_opensim.cpp animate.cpp compare_runs.cpp run_input.cpp shared_files.cpp)
target_link_libraries(stride PRIVATE stride_opensim_export stride_collocation stride_optimize stride_stability stride_simulate stride_model stride_common
  NLopt::nlopt_cxx Threads::Threads)
# `stride bench` finds the shipped running solution here when run outside the source tree.
target_compile_definitions(stride PRIVATE STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  STRIDE_VERSION="${PROJECT_VERSION}" STRIDE_YAML_CPP_VERSION="${yaml-cpp_VERSION}")
