# Fuzz targets of every parser of outside input (fuzz/README.md). Each fuzz_<name>.cpp defines
# LLVMFuzzerTestOneInput and is built twice:
#   - replay_<name> (always, with the tests): replay_main.cpp runs it over the seed corpus
#     fuzz/corpus/<name>/ and the crashes ever found, fuzz/regressions/<name>/ (CTest
#     fuzz.replay.<name>), so every finding stays a regression test in the ordinary build;
#   - fuzz_<name> (with -DJETDDP_FUZZ=ON, clang only): linked with -fsanitize=fuzzer; the
#     libraries are then compiled with the CMAKE_CXX_FLAGS scripts/fuzz sets
#     (-fsanitize=fuzzer-no-link,address,undefined).
set(JETDDP_FUZZ_TARGETS urdf srdf csv grid_resume arguments json)
set(JETDDP_FUZZ_LIBS_urdf jetddp::urdf)
set(JETDDP_FUZZ_LIBS_srdf jetddp::urdf)
set(JETDDP_FUZZ_LIBS_csv jetddp::core)
set(JETDDP_FUZZ_LIBS_grid_resume jetddp_app_parsers)
set(JETDDP_FUZZ_LIBS_arguments jetddp_app_parsers jetddp::nlopt)
set(JETDDP_FUZZ_LIBS_json jetddp::view)

foreach(name IN LISTS JETDDP_FUZZ_TARGETS)
  if(JETDDP_BUILD_TESTS)
    add_executable(replay_${name} fuzz_${name}.cpp replay_main.cpp)
    target_link_libraries(replay_${name} PRIVATE ${JETDDP_FUZZ_LIBS_${name}} jetddp_warnings)
    target_include_directories(replay_${name} PRIVATE ${PROJECT_SOURCE_DIR})
    add_test(NAME fuzz.replay.${name}
      COMMAND replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
              ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  if(JETDDP_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${JETDDP_FUZZ_LIBS_${name}} jetddp_warnings)
    target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
