# stride_opensim_export: a simulated run as OpenSim 4.x files (model, motion,
# ground reaction forces, external loads); no OpenSim needed.
add_library(stride_opensim_export
  planar_chain.cpp
  path_fit.cpp
  xml_writer.cpp
  opensim_export.cpp
)
target_include_directories(stride_opensim_export PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(stride_opensim_export PUBLIC stride_simulate stride_model stride_common PRIVATE NLopt::nlopt_cxx)
