# stride_model: the Simbody side of the model. The element modules
# (musclemodel/, contact/, passive/) add their element sources to it with
# target_sources, and keep their plain physics functions in libraries of their
# own that need no Simbody.
add_library(stride_model
  controls.cpp
  build_context.cpp
  runner_model.cpp
  model_summary.cpp
  implicit_terms.cpp
  opensim_names.cpp
)
target_include_directories(stride_model PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(stride_model PUBLIC stride_common SimTKsimbody SimTKmath SimTKcommon)
