# Measures of a simulated stride (docs/analysis.md): plain, stateless functions over
# sampled curves; no Simbody here.
add_library(stride_analysis
  measures.cpp
)
target_include_directories(stride_analysis PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(stride_analysis PUBLIC stride_common)
