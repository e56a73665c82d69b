find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per library folder: fewer heavy template link steps on 2 cores.
# Tests read the repository's data/ directly (JETDDP_TEST_DATA_DIR); the data-file lookup
# itself is tested in core/data_files_test.cpp.
function(jetddp_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE jetddp::jetddp jetddp_compiled_solvers GTest::gtest_main
    jetddp_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE JETDDP_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

jetddp_add_test(test_core
  core/shooting_problem_test.cpp
  core/state_space_test.cpp
  core/rigid_body_state_space_test.cpp
  core/data_files_test.cpp
  core/knot_cost_blocks_test.cpp)
jetddp_add_test(test_losses
  losses/loss_derivatives_test.cpp
  losses/elementwise_loss_test.cpp)
jetddp_add_test(test_autodiff
  autodiff/dynamics_derivatives_test.cpp
  autodiff/cost_derivatives_test.cpp
  autodiff/jet_size_test.cpp)
jetddp_add_test(test_models
  models/models_test.cpp
  models/thruster_rigid_body_test.cpp
  models/satellite_test.cpp
  models/kinematic_tree_test.cpp
  models/quadrotor_test.cpp
  costs/tree_costs_test.cpp)
jetddp_add_test(test_solvers
  solvers/lqr_test.cpp
  solvers/large_state_lqr_test.cpp
  solvers/column_sparse_products_test.cpp
  solvers/cartpole_swingup_test.cpp
  solvers/fddp_infeasible_test.cpp
  solvers/solver_status_test.cpp
  solvers/solver_option_fields_test.cpp
  solvers/stationarity_measure_test.cpp
  solvers/box_qp_test.cpp
  solvers/cholesky_solve_test.cpp
  solvers/kinked_qp_test.cpp
  solvers/piece_steps_test.cpp
  solvers/support_polish_test.cpp
  solvers/group_qp_test.cpp
  solvers/group_lasso_solve_test.cpp
  solvers/exact_l1_solve_test.cpp
  solvers/smoothing_continuation_test.cpp
  solvers/box_ddp_test.cpp
  solvers/nlopt_shooting_test.cpp
  solvers/satellite_tracking_test.cpp
  solvers/valkyrie_reach_test.cpp
  solvers/quadrotor_flight_test.cpp
  solvers/warm_start_test.cpp
  solvers/lambda_path_test.cpp
  solvers/side_by_side_trials_test.cpp)
jetddp_add_test(test_constraints
  constraints/constraint_derivatives_test.cpp
  constraints/augmented_lagrangian_test.cpp)
# A user's models with SolverOptions{} against L-BFGS (issue 24): its own program, whole solves.
jetddp_add_test(test_user_models
  solvers/user_models_vs_lbfgs_test.cpp)
# Its own program: scripts/test_threads builds it alone under ThreadSanitizer.
jetddp_add_test(test_threads
  solvers/thread_count_test.cpp)
jetddp_add_test(test_io
  io/output_test.cpp
  io/csv_table_test.cpp
  io/json_reader_test.cpp
  io/input_output_files_test.cpp)
jetddp_add_test(test_view
  view/scene_test.cpp
  view/view_page_test.cpp)
# Its own program: it replaces the global operator new to count allocations.
jetddp_add_test(test_no_allocation
  solvers/no_allocation_test.cpp)
jetddp_add_test(test_app
  app/cli_test.cpp
  app/grid_file_test.cpp
  app/arg_parser_test.cpp
  app/program_layer_test.cpp
  app/bad_input_test.cpp
  app/os_cases_test.cpp)
target_link_libraries(test_app PRIVATE jetddp_app_parsers jetddp_commands)
# One test per table line, discovered after linking: an edited table relinks test_app.
set_source_files_properties(app/bad_input_test.cpp PROPERTIES
  OBJECT_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/bad_inputs.tsv)
target_compile_definitions(test_app PRIVATE
  JETDDP_BAD_INPUTS="${CMAKE_CURRENT_SOURCE_DIR}/app/bad_inputs.tsv"
  JETDDP_BAD_INPUT_FILES="${CMAKE_CURRENT_SOURCE_DIR}/app/bad_input_files")
target_compile_definitions(test_app PRIVATE JETDDP_CLI="$<TARGET_FILE:jetddp_cli>")
add_dependencies(test_app jetddp_cli)

# The viewer in a real browser (Debian's chromium, headless; scripts/test installs it): every
# built-in problem's page, mpc and path-cell pages and the examples' run folders, rendered and
# checked (tests/view/browser_view_test.py).
if(JETDDP_BUILD_EXAMPLES)
  find_program(JETDDP_PYTHON3 python3 REQUIRED)
  add_test(NAME view.browser
    COMMAND ${JETDDP_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/view/browser_view_test.py
      --jetddp $<TARGET_FILE:jetddp_cli> --examples ${PROJECT_BINARY_DIR}/examples)
  set_tests_properties(view.browser PROPERTIES FIXTURES_REQUIRED example_run_folders
    TIMEOUT 900)
endif()

# The installed package: install into a prefix, build examples/consumer against it with
# find_package(jetddp) (jetddp::core only), run it (scripts/test_install).
add_test(NAME package.install_and_consume
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/test_install ${PROJECT_BINARY_DIR})
set_tests_properties(package.install_and_consume PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
# The API reference builds with no warning beyond the listed ones (scripts/check_api_docs).
if(JETDDP_DOXYGEN)
  add_test(NAME docs.api_reference
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_api_docs ${PROJECT_BINARY_DIR})
  set_tests_properties(docs.api_reference PROPERTIES TIMEOUT 300)
endif()
# docs/tutorial.md as a reader runs it: install, a model of one's own, its program and Python
# module, every command of the page (scripts/run_tutorial; the build must be <source>/build).
# And the README quotes the first command's summary as the program prints it
# (scripts/check_readme). Both use the README's build/.
if(PROJECT_BINARY_DIR STREQUAL "${PROJECT_SOURCE_DIR}/build" AND JETDDP_BUILD_PYTHON)
  add_test(NAME docs.tutorial COMMAND ${PROJECT_SOURCE_DIR}/scripts/run_tutorial)
  set_tests_properties(docs.tutorial PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
  add_test(NAME docs.readme_summary COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_readme README.md
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs.readme_summary PROPERTIES TIMEOUT 300)
endif()
