find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per library folder: fewer heavy template link steps on 2 cores.
function(jetddp_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE jetddp::jetddp GTest::gtest_main jetddp_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

jetddp_add_test(test_core
  core/shooting_problem_test.cpp
  core/state_space_test.cpp
  core/rigid_body_state_space_test.cpp)
jetddp_add_test(test_losses
  losses/loss_derivatives_test.cpp
  losses/elementwise_loss_test.cpp)
jetddp_add_test(test_autodiff
  autodiff/dynamics_derivatives_test.cpp
  autodiff/cost_derivatives_test.cpp)
jetddp_add_test(test_models
  models/models_test.cpp
  models/thruster_rigid_body_test.cpp
  models/satellite_test.cpp
  models/kinematic_tree_test.cpp
  costs/tree_costs_test.cpp)
target_compile_definitions(test_models PRIVATE
  JETDDP_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/../shared/reference"
  JETDDP_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/models/robots")
jetddp_add_test(test_solvers
  solvers/lqr_test.cpp
  solvers/cartpole_swingup_test.cpp
  solvers/fddp_infeasible_test.cpp
  solvers/solver_status_test.cpp
  solvers/box_qp_test.cpp
  solvers/box_ddp_test.cpp
  solvers/nlopt_shooting_test.cpp
  solvers/satellite_tracking_test.cpp
  solvers/valkyrie_reach_test.cpp)
target_compile_definitions(test_solvers PRIVATE
  JETDDP_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/../shared/reference"
  JETDDP_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/models/robots")
# Its own program: it replaces the global operator new to count allocations.
jetddp_add_test(test_no_allocation
  solvers/no_allocation_test.cpp)
target_compile_definitions(test_no_allocation PRIVATE
  JETDDP_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/models/robots")
jetddp_add_test(test_app
  app/cli_test.cpp)
target_compile_definitions(test_app PRIVATE JETDDP_CLI="$<TARGET_FILE:jetddp_cli>"
  JETDDP_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/../shared/reference"
  JETDDP_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/models/robots")
add_dependencies(test_app jetddp_cli)
