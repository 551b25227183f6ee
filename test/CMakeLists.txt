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

# --- optimize ---
stride_test(test_optimizers SOURCES test_optimizers.cpp LIBS stride_optimizers)
stride_test(test_objectives SOURCES test_objectives.cpp LIBS stride_optimize)
stride_test(test_optimize_job SOURCES test_optimize_job.cpp LIBS stride_optimize)

# --- app (command-line) ---
stride_test(test_cli SOURCES test_cli.cpp)
target_compile_definitions(test_cli PRIVATE STRIDE_EXE="$<TARGET_FILE:stride>")
add_dependencies(test_cli stride)

# --- crash safety (kills `stride optimize` and resumes it) ---
stride_test(test_kill_resume SOURCES test_kill_resume.cpp LIBS stride_simulate)
target_compile_definitions(test_kill_resume PRIVATE STRIDE_EXE="$<TARGET_FILE:stride>")
add_dependencies(test_kill_resume stride)
