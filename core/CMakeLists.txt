add_library(jetddp_core STATIC
  solver_status.cpp)
target_include_directories(jetddp_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(jetddp_core PUBLIC Eigen3::Eigen PRIVATE jetddp_warnings)
