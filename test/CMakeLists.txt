find_package(GTest REQUIRED)
include(GoogleTest)

# stride_test(<name> SOURCES <files...> LIBS <targets...>)
# One executable per test file; each module owner adds its lines in its section.
function(stride_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

# --- common ---
stride_test(test_common SOURCES test_config.cpp LIBS stride_common)

# --- musclemodel ---
stride_test(test_muscle_physics SOURCES test_muscle_physics.cpp test_muscle_config.cpp LIBS stride_muscle_physics)
stride_test(test_muscle_element SOURCES test_muscle_element.cpp LIBS stride_model stride_muscle_physics)
stride_test(test_muscle_model SOURCES test_muscle_model.cpp LIBS stride_model stride_muscle_physics)

# --- contact / passive ---
stride_test(test_contact SOURCES test_contact.cpp LIBS stride_model stride_contact_physics)
stride_test(test_passive SOURCES test_passive.cpp LIBS stride_model stride_passive_physics)
stride_test(test_contact_model SOURCES test_contact_model.cpp LIBS stride_model)

# --- analysis and files ---
stride_test(test_files SOURCES test_table.cpp test_reference_data.cpp LIBS stride_common)
stride_test(test_measures SOURCES test_measures.cpp LIBS stride_analysis)

# --- model ---
stride_test(test_model SOURCES test_model.cpp LIBS stride_model stride_common)
stride_test(test_custom_element SOURCES test_custom_element.cpp LIBS stride_model stride_common)

# --- simulate ---
stride_test(test_simulate SOURCES test_simulate.cpp LIBS stride_simulate)
stride_test(test_committed_results SOURCES test_committed_results.cpp LIBS stride_optimize)
stride_test(test_ros2 SOURCES test_ros2.cpp LIBS stride_simulate stride_muscle_physics stride_contact_physics)

# --- optimize ---
stride_test(test_optimizers SOURCES test_optimizers.cpp LIBS stride_optimizers)
stride_test(test_gradients SOURCES test_gradients.cpp LIBS stride_optimizers)
stride_test(test_constraints SOURCES test_constraints.cpp LIBS stride_optimize)
stride_test(test_objectives SOURCES test_objectives.cpp LIBS stride_optimize)
stride_test(test_optimize_job SOURCES test_optimize_job.cpp LIBS stride_optimize)
stride_test(test_sweep SOURCES test_sweep.cpp LIBS stride_optimize)
stride_test(test_model_changes SOURCES test_model_changes.cpp LIBS stride_optimize)
stride_test(test_removal SOURCES test_removal.cpp LIBS stride_optimize)

# --- stability ---
stride_test(test_stability SOURCES test_stability.cpp LIBS stride_stability)
stride_test(test_stability_runner SOURCES test_stability_runner.cpp LIBS stride_stability)

# --- app (command-line) ---
stride_test(test_cli SOURCES test_cli.cpp)
target_compile_definitions(test_cli PRIVATE STRIDE_EXE="$<TARGET_FILE:stride>")
target_include_directories(test_cli PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_cli stride)

# --- plugins and the installed package (docs/extending.md) ---
# A plugin built in the tree, loaded by the tests at run time.
add_library(stride_test_plugin MODULE plugin_fixture.cpp)
target_link_libraries(stride_test_plugin PRIVATE stride_model)
stride_test(test_plugins SOURCES test_plugins.cpp LIBS stride_optimize)
target_compile_definitions(test_plugins PRIVATE STRIDE_TEST_PLUGIN="$<TARGET_FILE:stride_test_plugin>"
                                                STRIDE_EXE="$<TARGET_FILE:stride>")
add_dependencies(test_plugins stride_test_plugin stride)
# Install this build into a temporary prefix, build examples/plugin against
# the package and run the installed `stride` on a model and an experiment that
# use its element and objective (about a minute, mostly compiling the plugin).
add_test(NAME install_plugin
  COMMAND bash ${PROJECT_SOURCE_DIR}/test/install_plugin_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CXX_COMPILER} "${CMAKE_CXX_COMPILER_LAUNCHER}")
set_tests_properties(install_plugin PROPERTIES TIMEOUT 600)

# --- OpenSim export: chain kinematics against Simbody, path fits, the full-stride motion ---
stride_test(test_opensim_export SOURCES test_opensim_export.cpp LIBS stride_opensim_export)

# --- studies: the figure script studies/plot_study.py (Python unittest; needs the system
# /usr/bin/python3 with python3-matplotlib, exits 77 = skipped without it; ~6 s CPU) ---
if(EXISTS /usr/bin/python3)
  add_test(NAME plot_study COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/plot_study_test.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(plot_study PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  # study 3's figures and README table on stand-in results (~5 s CPU)
  add_test(NAME plot_study3 COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/plot_study3_test.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(plot_study3 PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  # study 2's README table on stand-in results (~1 s CPU)
  add_test(NAME table_study2 COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/table_study2_test.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(table_study2 PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  # stride export-opensim: the .osim, .mot and loads against the model file (~10 s CPU)
  add_test(NAME opensim_export COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/opensim_export_test.py
           $<TARGET_FILE:stride> ${PROJECT_SOURCE_DIR})
  set_tests_properties(opensim_export PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  # docs/experiment.md documents every key the loaders accept (reads the sources; < 1 s)
  add_test(NAME experiment_doc COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/experiment_doc_test.py
           ${PROJECT_SOURCE_DIR})
  # stride compare: the table against two summaries (< 1 s)
  add_test(NAME compare_runs COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/compare_test.py $<TARGET_FILE:stride>)
  # stride animate: a GIF of the shipped solution (~20 s CPU)
  add_test(NAME animate COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/animate_test.py
           $<TARGET_FILE:stride> ${PROJECT_SOURCE_DIR})
  set_tests_properties(animate PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
else()
  message(STATUS "plot_study test not registered: no /usr/bin/python3")
endif()

# --- crash safety (kills `stride optimize` and resumes it) ---
stride_test(test_kill_resume SOURCES test_kill_resume.cpp LIBS stride_simulate)
target_compile_definitions(test_kill_resume PRIVATE STRIDE_EXE="$<TARGET_FILE:stride>")
add_dependencies(test_kill_resume stride)

# --- MPI (only when Open MPI is found): the stride command under mpirun ---
if(MPI_CXX_FOUND)
  stride_test(test_mpi SOURCES test_mpi.cpp)
  target_compile_definitions(test_mpi PRIVATE STRIDE_EXE="$<TARGET_FILE:stride>"
                                              STRIDE_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(test_mpi stride)
endif()

# --- the exit-code promise (issue 30): one test per class of defect ---
stride_test(test_option_parser SOURCES test_option_parser.cpp test_yaml_input.cpp test_run_directory.cpp
  LIBS stride_common)
stride_test(test_exit_codes SOURCES test_exit_codes.cpp LIBS stride_simulate)
target_compile_definitions(test_exit_codes PRIVATE STRIDE_EXE="$<TARGET_FILE:stride>")
target_include_directories(test_exit_codes PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_exit_codes stride)
# --- collocation ---
stride_test(test_collocation SOURCES test_collocation.cpp LIBS stride_collocation)
