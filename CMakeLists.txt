# JetDDP: sparsity-inducing optimal control via DDP with Ceres Jets.
cmake_minimum_required(VERSION 3.16...3.25)
project(jetddp VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(JETDDP_BUILD_TESTS "Build the gtest suite" ON)
option(JETDDP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(JETDDP_BUILD_EXAMPLES "Build the example programs" ON)
option(JETDDP_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
# Jets are fixed-size Eigen vectors: SIMD width changes their speed a lot (see TOOLCHAIN.md).
# Every object of a build uses the same flag, so Jet layouts never mix.
option(JETDDP_MARCH_NATIVE "Compile for the host CPU (-march=native)" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Ceres is used for ceres/jet.h only: take its include directory, never link the library
# (which drags glog, gflags, SuiteSparse and BLAS onto the link line).
find_path(JETDDP_CERES_INCLUDE_DIR ceres/jet.h REQUIRED)
find_package(NLopt 2.7 REQUIRED)

add_library(jetddp_warnings INTERFACE)
target_compile_options(jetddp_warnings INTERFACE -Wall -Wextra
  $<$<BOOL:${JETDDP_WARNINGS_AS_ERRORS}>:-Werror>)
if(JETDDP_MARCH_NATIVE)
  add_compile_options(-march=native)
  # GCC 12's own AVX-512 intrinsic headers raise false -Wmaybe-uninitialized warnings inside
  # Eigen (GCC bug 105593, fixed in GCC 13); 8-wide vectors do not help 4-8 wide Jets anyway.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    add_compile_options(-mno-avx512f)
  endif()
endif()

add_subdirectory(core)
add_subdirectory(autodiff)
add_subdirectory(losses)
add_subdirectory(models)
add_subdirectory(costs)
add_subdirectory(solvers)
add_subdirectory(problems)

add_library(jetddp INTERFACE)
add_library(jetddp::jetddp ALIAS jetddp)
target_link_libraries(jetddp INTERFACE jetddp_core jetddp_autodiff jetddp_losses jetddp_models
  jetddp_costs jetddp_solvers jetddp_problems)

add_subdirectory(app)

if(JETDDP_BUILD_EXAMPLES OR JETDDP_BUILD_TESTS)
  enable_testing()
endif()
if(JETDDP_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(JETDDP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(JETDDP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
