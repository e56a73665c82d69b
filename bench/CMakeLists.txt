find_package(benchmark REQUIRED)
foreach(bench bench_cartpole_solvers bench_derivatives bench_box_qp bench_satellite
              bench_valkyrie bench_mpc)
  add_executable(${bench} ${bench}.cpp)
  target_link_libraries(${bench} PRIVATE jetddp::jetddp benchmark::benchmark jetddp_warnings)
endforeach()
