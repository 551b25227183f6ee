add_executable(stride main.cpp bench.cpp version.cpp gradient_check.cpp export_opensim.cpp animate.cpp compare_runs.cpp run_input.cpp shared_files.cpp)
# Open MPI before everything else: Debian's sequential MUMPS (under IPOPT, for
# collocation/) exports stand-in MPI_Init and MPI_Comm_rank, and whichever
# library loads first answers for MPI_COMM_WORLD (loaded before libmpi, every
# rank is rank 0; test_mpi's runs fail under ASan's link order). The loader
# takes the executable's own libraries in link order, MUMPS only after IPOPT.
if(MPI_CXX_FOUND)
  target_link_libraries(stride PRIVATE MPI::MPI_CXX)
endif()
target_link_libraries(stride PRIVATE stride_opensim_export stride_collocation stride_optimize stride_stability stride_simulate stride_model stride_common
  NLopt::nlopt_cxx Threads::Threads)
# `stride bench` finds the shipped running solution here when run outside the source tree.
target_compile_definitions(stride PRIVATE STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  STRIDE_VERSION="${PROJECT_VERSION}" STRIDE_YAML_CPP_VERSION="${yaml-cpp_VERSION}")
