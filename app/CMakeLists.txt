# The jetddp program. Each built-in problem is one file in problems/ (it registers itself and
# instantiates the solvers for its model once); the commands know no problem by name.

# The parsers of the program's outside input (flags, axes, grid files), apart so that the unit
# tests and the fuzz targets (fuzz/) link them without the problems.
add_library(jetddp_app_parsers STATIC
  arg_parser.cpp
  grid_axis.cpp
  grid_file.cpp)
target_link_libraries(jetddp_app_parsers PUBLIC jetddp::core PRIVATE jetddp_warnings)
target_include_directories(jetddp_app_parsers PUBLIC ${PROJECT_SOURCE_DIR})

add_executable(jetddp_cli
  main.cpp
  problem_registry.cpp
  run_settings.cpp
  solve_command.cpp
  compare_command.cpp
  grid_command.cpp
  lambda_cells.cpp
  path_command.cpp
  selection_run.cpp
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
target_link_libraries(jetddp_cli PRIVATE jetddp_app_parsers jetddp::jetddp jetddp_warnings)
