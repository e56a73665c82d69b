foreach(example cartpole_swingup custom_model ddp_vs_lbfgs kinematic_tree_reach)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE jetddp::jetddp jetddp_warnings)
  # Smoke tests: each example exits non-zero when it misses its physical goal.
  add_test(NAME example.${example} COMMAND ${example})
endforeach()
target_compile_definitions(kinematic_tree_reach PRIVATE
  JETDDP_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/models/robots")
