foreach(example cartpole_swingup custom_model ddp_vs_lbfgs kinematic_tree_reach quadrotor_flight
                mpc_cartpole)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE jetddp::jetddp jetddp_compiled_solvers jetddp_warnings)
  # Smoke tests: each example exits non-zero when it misses its physical goal.
  add_test(NAME example.${example} COMMAND ${example})
endforeach()
# The run folders written through the library (io/, view/), as `jetddp solve --out` does, with
# each model's scene and view.html (played in a browser by the view.browser test).
add_test(NAME example.cartpole_swingup.run_folder
  COMMAND cartpole_swingup ${CMAKE_CURRENT_BINARY_DIR}/cartpole_run)
add_test(NAME example.custom_model.run_folder
  COMMAND custom_model ${CMAKE_CURRENT_BINARY_DIR}/unicycle_run)
add_test(NAME example.quadrotor_flight.run_folder
  COMMAND quadrotor_flight ${CMAKE_CURRENT_BINARY_DIR}/quadrotor_run)
add_test(NAME example.kinematic_tree_reach.run_folder
  COMMAND kinematic_tree_reach ${CMAKE_CURRENT_BINARY_DIR}/branch_robot_run)
set_tests_properties(example.cartpole_swingup.run_folder example.custom_model.run_folder
  example.quadrotor_flight.run_folder example.kinematic_tree_reach.run_folder
  PROPERTIES FIXTURES_SETUP example_run_folders)
