# stride_optimizers: optimizers over the unit box and batch evaluators. No
# Simbody here: the runner problem plugs its simulations in through
# CandidateEvaluator / BatchEvaluator (optimize/evaluator.h).
add_library(stride_optimizers
  evaluator.cpp
  rng.cpp
  checkpoint_io.cpp
  run_tracker.cpp
  optimizer.cpp
  batch_optimizer.cpp
  option_reading.cpp
  simulated_annealing.cpp
  cmaes.cpp
  nlopt_optimizer.cpp
  finite_differences.cpp
  nlopt_gradient.cpp
  chain.cpp
  optimizer_registry.cpp
)
target_include_directories(stride_optimizers PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(stride_optimizers
  PUBLIC stride_common yaml-cpp Eigen3::Eigen Threads::Threads
  PRIVATE NLopt::nlopt_cxx)

# stride_optimize: the runner problem on top of the optimizers (Simbody side):
# experiment files, decision variables, objectives and penalties (one per file
# in objectives/), the per-thread evaluator and the `stride optimize` job.
add_library(stride_optimize
  cost_term.cpp
  design_variables.cpp
  experiment.cpp
  problem_fingerprint.cpp
  model_changes.cpp
  runner_evaluator.cpp
  optimize_job.cpp
  sweep.cpp
  mpi_launch.cpp
  objectives/tracking.cpp
  objectives/min_cot.cpp
  objectives/min_act.cpp
  objectives/min_stress.cpp
  objectives/max_speed.cpp
  objectives/periodicity.cpp
  objectives/vertical_periodicity.cpp
  objectives/passive_moments.cpp
  objectives/grf_impulse.cpp
  objectives/target_speed.cpp
  objectives/speed_range.cpp
  constraint.cpp
  constraints/periodicity.cpp
  constraints/vertical_periodicity.cpp
  constraints/grf_impulse.cpp
  constraints/speed.cpp
)
target_include_directories(stride_optimize PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(stride_optimize PUBLIC stride_optimizers stride_simulate)

# Optimization over MPI ranks (optimize/mpi_job.h), when Open MPI is found
# (libopenmpi-dev); without it `stride optimize` runs on one machine only.
if(MPI_CXX_FOUND)
  target_sources(stride_optimize PRIVATE mpi_evaluator.cpp mpi_job.cpp)
  target_compile_definitions(stride_optimize PRIVATE STRIDE_HAVE_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  target_link_libraries(stride_optimize PRIVATE MPI::MPI_CXX)
endif()
