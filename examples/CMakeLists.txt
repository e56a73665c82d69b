foreach(example cartpole_swingup custom_model ddp_vs_lbfgs kinematic_tree_reach quadrotor_flight
                mpc_cartpole)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE jetddp::jetddp jetddp_compiled_solvers jetddp_warnings)
  # Smoke tests: each example exits non-zero when it misses its physical goal.
  add_test(NAME example.${example} COMMAND ${example})
endforeach()
# The run folder written through the library (io/), as `jetddp solve --out` does.
add_test(NAME example.cartpole_swingup.run_folder
  COMMAND cartpole_swingup ${CMAKE_CURRENT_BINARY_DIR}/cartpole_run)
