# The jetddp program. Each built-in problem is one file in problems/ (it registers itself and
# instantiates the solvers for its model once); the commands know no problem by name.
#
# The program's parts are libraries so that the Python module (python/) runs the very same
# code: the parsers, the run settings and registry (jetddp_program), the built-in problems
# (jetddp_builtin_problems, an object library: each file registers itself at static
# initialisation, which a static archive would drop as unreferenced). They are compiled once,
# position independent, for the program and the module alike.

# The parsers of the program's outside input (flags, axes, grid files), apart so that the unit
# tests and the fuzz targets (fuzz/) link them without the problems.
add_library(jetddp_app_parsers STATIC
  arg_parser.cpp
  grid_axis.cpp
  grid_file.cpp)
target_link_libraries(jetddp_app_parsers PUBLIC jetddp::core
  PRIVATE $<BUILD_INTERFACE:jetddp_warnings>)
target_include_directories(jetddp_app_parsers PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)

# The registry, the run settings (flags -> SolverOptions, losses, bounds) and the lambda-path
# cells: what a problem entry, built in or a user's (python/jetddp_python.hpp), needs to be
# prepared and solved, alone or along a path.
# Installed as jetddp::program (find_package(jetddp COMPONENTS python)).
add_library(jetddp_program STATIC
  problem_registry.cpp
  run_settings.cpp
  lambda_cells.cpp)
target_link_libraries(jetddp_program PUBLIC jetddp_app_parsers jetddp::jetddp
  PRIVATE $<BUILD_INTERFACE:jetddp_warnings>)
set_target_properties(jetddp_app_parsers PROPERTIES EXPORT_NAME app_parsers)
set_target_properties(jetddp_program PROPERTIES EXPORT_NAME program)

add_library(jetddp_builtin_problems OBJECT
  problems/cartpole.cpp
  problems/pendulum.cpp
  problems/double_integrator.cpp
  problems/satellite.cpp
  problems/valkyrie.cpp
  problems/quadrotor.cpp)
target_link_libraries(jetddp_builtin_problems PUBLIC jetddp_program PRIVATE jetddp_warnings)

set_target_properties(jetddp_app_parsers jetddp_program jetddp_builtin_problems
  PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The commands (app/command_table.cpp lists them), apart from main.cpp so that the tests of the
# program layer link them, and the Python module runs the comparison, the closed loop and the
# lambda search they are made of (compareSolvers, closedLoopRun, searchForTarget). Installed as
# jetddp::commands: a user's own program over the registry (its own problems registered).
add_library(jetddp_commands STATIC
  command_table.cpp
  solve_command.cpp
  compare_command.cpp
  grid_command.cpp
  path_command.cpp
  selection_run.cpp
  target_search.cpp
  mpc_command.cpp
  view_command.cpp)
target_link_libraries(jetddp_commands PUBLIC jetddp_program
  PRIVATE $<BUILD_INTERFACE:jetddp_warnings>)
set_target_properties(jetddp_commands PROPERTIES EXPORT_NAME commands
  POSITION_INDEPENDENT_CODE ON)

add_executable(jetddp_cli main.cpp)
set_target_properties(jetddp_cli PROPERTIES OUTPUT_NAME jetddp
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(jetddp_cli PRIVATE jetddp_commands jetddp_builtin_problems jetddp_program
  jetddp_warnings)
