add_executable(jetddp_cli
  main.cpp
  arg_parser.cpp
  solve_command.cpp
  compare_command.cpp
  grid_command.cpp
  grid_axis.cpp
  run_settings.cpp
  summary.cpp
  json_writer.cpp)
set_target_properties(jetddp_cli PROPERTIES OUTPUT_NAME jetddp
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(jetddp_cli PRIVATE JETDDP_VERSION="${PROJECT_VERSION}")
target_link_libraries(jetddp_cli PRIVATE jetddp::jetddp jetddp_warnings)
