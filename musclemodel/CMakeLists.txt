# stride_muscle_physics: the Hill muscle as plain functions (curves, activation,
# energetics, path polynomials) and the checked reading of a muscle's model-file
# entry. No Simbody, so it is testable without a System.
add_library(stride_muscle_physics
  hill_physics.cpp
  muscle_path.cpp
  hill_config.cpp
)
target_include_directories(stride_muscle_physics PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(stride_muscle_physics PUBLIC stride_common)

# The Simbody element (HillMuscle) lives in stride_model.
target_sources(stride_model PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/hill_muscle.cpp
                                    ${CMAKE_CURRENT_SOURCE_DIR}/joint_torque_actuator.cpp)
target_link_libraries(stride_model PUBLIC stride_muscle_physics)
