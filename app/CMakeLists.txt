# The jetddp program. Each built-in problem is one file in problems/ (it registers itself and
# instantiates the solvers for its model once); the commands know no problem by name.
add_executable(jetddp_cli
  main.cpp
  arg_parser.cpp
  problem_registry.cpp
  run_settings.cpp
  solve_command.cpp
  compare_command.cpp
  grid_command.cpp
  grid_axis.cpp
  mpc_command.cpp
  problems/cartpole.cpp
  problems/pendulum.cpp
  problems/double_integrator.cpp
  problems/satellite.cpp
  problems/valkyrie.cpp
  problems/quadrotor.cpp)
set_target_properties(jetddp_cli PROPERTIES OUTPUT_NAME jetddp
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(jetddp_cli PRIVATE JETDDP_VERSION="${PROJECT_VERSION}")
target_link_libraries(jetddp_cli PRIVATE jetddp::jetddp jetddp_warnings)
