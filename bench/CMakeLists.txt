find_package(benchmark REQUIRED)
foreach(bench bench_cartpole_solvers bench_derivatives bench_box_qp bench_satellite
              bench_valkyrie bench_mpc bench_sparse_convergence bench_phase_profile
              bench_scaling bench_thread_ratio)
  add_executable(${bench} ${bench}.cpp)
  target_link_libraries(${bench} PRIVATE jetddp::jetddp jetddp_compiled_solvers benchmark::benchmark
    jetddp_warnings)
endforeach()
target_compile_definitions(bench_sparse_convergence PRIVATE
  JETDDP_BEST_KNOWN_COSTS="${CMAKE_CURRENT_SOURCE_DIR}/best_known_costs.csv")
