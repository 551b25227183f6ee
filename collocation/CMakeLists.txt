# stride_collocation: the one-step problem by direct collocation with IPOPT
# (Debian's coinor-libipopt-dev, found through pkg-config), from the same
# experiment files, System and force elements as shooting.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
add_library(stride_collocation
  transcription.cpp
  ipopt_problem.cpp
  collocation_job.cpp
)
target_include_directories(stride_collocation PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(stride_collocation PUBLIC stride_optimize PkgConfig::IPOPT)
