# JetDDP: sparsity-inducing optimal control via DDP with Ceres Jets.
#
# Targets (exported as jetddp::<name> by `cmake --install`, found with find_package(jetddp)):
#   core      the header library (state spaces, Jet derivatives, losses, models, costs, the
#             DDP family of solvers) + the compiled status, data-file and output (io/) code;
#             needs Eigen 3.4 and ceres/jet.h only
#   urdf      URDF/SRDF loading (satellite, kinematic trees): + urdfdom, TinyXML
#   view      scene descriptions and the run viewer's HTML page (three.js inlined): core only
#   nlopt     the NLopt single-shooting solver: + NLopt
#   problems  the built-in reference problems (cart-pole, satellite, Valkyrie, ...): urdf
#   jetddp    all of the above
cmake_minimum_required(VERSION 3.16...3.25)
project(jetddp VERSION 0.2.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(JETDDP_BUILD_TESTS "Build the gtest suite" ON)
option(JETDDP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(JETDDP_BUILD_EXAMPLES "Build the example programs" ON)
option(JETDDP_BUILD_PYTHON "Build the Python module jetddp (pybind11, python/)" ON)
option(JETDDP_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
# Jets are fixed-size Eigen vectors: SIMD width changes their speed a lot. The flag applies
# to JetDDP's own objects only (it is not part of the exported usage requirements): a
# consumer chooses its own architecture flags. The compiled library parts pass no
# SIMD-aligned Eigen types across their interface, so mixing flags is safe.
option(JETDDP_FUZZ "Build the libFuzzer targets in fuzz/ (clang; scripts/fuzz)" OFF)
# The knots of a DDP iteration on several threads (core/knot_parallel.hpp, SolverOptions::threads):
# GCC's libgomp, or clang's libomp (Debian libomp-14-dev). Off: every knot on the calling thread.
option(JETDDP_OPENMP "Compute the knots of an iteration on several threads (OpenMP)" ON)
option(JETDDP_MARCH_NATIVE "Compile JetDDP's own targets for the host CPU (-march=native)" ON)

include(GNUInstallDirs)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
if(JETDDP_OPENMP)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
endif()
# Ceres is used for ceres/jet.h only: take its include directory, never link the library
# (which drags glog, gflags, SuiteSparse and BLAS onto the link line).
find_path(JETDDP_CERES_INCLUDE_DIR ceres/jet.h REQUIRED)
find_package(NLopt 2.7 REQUIRED)
find_package(urdfdom REQUIRED)
# urdfdom parses with TinyXML (its own dependency): the SRDF reader uses it too.
find_path(JETDDP_TINYXML_INCLUDE_DIR tinyxml.h REQUIRED)
find_library(JETDDP_TINYXML_LIBRARY tinyxml REQUIRED)
# TinyXML as a target, so that the exported jetddp::urdf names it rather than this machine's
# path to the library (the installed package's config finds it anew: jetddpConfig.cmake).
add_library(jetddp_tinyxml::tinyxml UNKNOWN IMPORTED)
set_target_properties(jetddp_tinyxml::tinyxml PROPERTIES IMPORTED_LOCATION ${JETDDP_TINYXML_LIBRARY})

add_library(jetddp_warnings INTERFACE)
target_compile_options(jetddp_warnings INTERFACE -Wall -Wextra
  $<$<BOOL:${JETDDP_WARNINGS_AS_ERRORS}>:-Werror>)
set(JETDDP_ARCH_FLAGS "")
if(JETDDP_MARCH_NATIVE)
  set(JETDDP_ARCH_FLAGS -march=native)
  # GCC 12's own AVX-512 intrinsic headers raise false -Wmaybe-uninitialized warnings inside
  # Eigen (GCC bug 105593, fixed in GCC 13); 8-wide vectors do not help 4-8 wide Jets anyway.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    list(APPEND JETDDP_ARCH_FLAGS -mno-avx512f)
  endif()
endif()
# Every object JetDDP builds (libraries, program, tests, examples, benchmarks) uses the same
# flags, so Jet layouts never mix inside this build.
target_compile_options(jetddp_warnings INTERFACE ${JETDDP_ARCH_FLAGS})

set(JETDDP_INSTALL_INCLUDE_DIR ${CMAKE_INSTALL_INCLUDEDIR}/jetddp)
set(JETDDP_INSTALL_DATA_DIR ${CMAKE_INSTALL_DATADIR}/jetddp)
set(JETDDP_INSTALL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/jetddp)

# --- core: headers of every folder but the URDF loaders, + status, data files, io ---
add_library(jetddp_core STATIC
  core/solver_status.cpp
  core/data_files.cpp
  io/csv_table.cpp
  io/input_files.cpp
  io/json_reader.cpp
  io/json_writer.cpp
  io/output_files.cpp
  io/run_summary.cpp)
add_library(jetddp::core ALIAS jetddp_core)
set_target_properties(jetddp_core PROPERTIES EXPORT_NAME core OUTPUT_NAME jetddp_core)
target_compile_features(jetddp_core PUBLIC cxx_std_17)
# core/version.hpp, written from this file's project() line: the version's one source.
configure_file(core/version.hpp.in ${PROJECT_BINARY_DIR}/generated/core/version.hpp @ONLY)
target_include_directories(jetddp_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${JETDDP_INSTALL_INCLUDE_DIR}>)
target_include_directories(jetddp_core SYSTEM PUBLIC $<BUILD_INTERFACE:${JETDDP_CERES_INCLUDE_DIR}>)
target_link_libraries(jetddp_core PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:jetddp_warnings>)
if(JETDDP_OPENMP)
  # Public: the parallel loops are in the solver headers, compiled in the consumer's objects.
  target_link_libraries(jetddp_core PUBLIC OpenMP::OpenMP_CXX)
  # Eigen would otherwise split large products over OpenMP's threads by itself, with blocking
  # that depends on their number (results would differ in the last bits between thread
  # counts) and regardless of SolverOptions::threads.
  target_compile_definitions(jetddp_core PUBLIC EIGEN_DONT_PARALLELIZE)
endif()
# Where findDataFile looks after $JETDDP_DATA_DIR and <program>/../share/jetddp.
set_property(SOURCE core/data_files.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  JETDDP_INSTALL_DATA_DIR="${CMAKE_INSTALL_PREFIX}/${JETDDP_INSTALL_DATA_DIR}"
  JETDDP_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# --- urdf: URDF and SRDF loading ---
add_library(jetddp_urdf STATIC
  models/satellite_urdf.cpp
  models/kinematic_tree_urdf.cpp
  models/srdf_group.cpp
  models/urdf_reading.cpp)
add_library(jetddp::urdf ALIAS jetddp_urdf)
set_target_properties(jetddp_urdf PROPERTIES EXPORT_NAME urdf OUTPUT_NAME jetddp_urdf)
target_include_directories(jetddp_urdf PRIVATE ${JETDDP_TINYXML_INCLUDE_DIR})
target_link_libraries(jetddp_urdf PUBLIC jetddp_core urdfdom::urdfdom_model
  PRIVATE jetddp_tinyxml::tinyxml $<BUILD_INTERFACE:jetddp_warnings>)

# --- view: scene descriptions and the run viewer's self-contained HTML page ---
# The page inlines view/assets/ (three.js, the viewer): compiled in as string literals, so the
# program and the library write a page with no files beside them.
set(JETDDP_VIEW_ASSETS view/assets/viewer.html view/assets/viewer.js view/assets/three.min.js)
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/view_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DASSETS_DIR=${PROJECT_SOURCE_DIR}/view/assets
    -DOUTPUT=${PROJECT_BINARY_DIR}/view_assets.cpp -P ${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake
  DEPENDS ${JETDDP_VIEW_ASSETS} cmake/embed_assets.cmake
  COMMENT "Embedding the viewer's assets")
add_library(jetddp_view STATIC
  view/scene.cpp
  view/scene_reader.cpp
  view/model_scenes.cpp
  view/view_page.cpp
  ${PROJECT_BINARY_DIR}/view_assets.cpp)
add_library(jetddp::view ALIAS jetddp_view)
set_target_properties(jetddp_view PROPERTIES EXPORT_NAME view OUTPUT_NAME jetddp_view)
target_link_libraries(jetddp_view PUBLIC jetddp_core PRIVATE $<BUILD_INTERFACE:jetddp_warnings>)

# --- nlopt: single shooting with NLopt ---
add_library(jetddp_nlopt INTERFACE)
add_library(jetddp::nlopt ALIAS jetddp_nlopt)
set_target_properties(jetddp_nlopt PROPERTIES EXPORT_NAME nlopt)
target_link_libraries(jetddp_nlopt INTERFACE jetddp_core NLopt::nlopt)

# --- problems: the built-in reference problems ---
add_library(jetddp_problems INTERFACE)
add_library(jetddp::problems ALIAS jetddp_problems)
set_target_properties(jetddp_problems PROPERTIES EXPORT_NAME problems)
target_link_libraries(jetddp_problems INTERFACE jetddp_urdf)

add_library(jetddp INTERFACE)
add_library(jetddp::jetddp ALIAS jetddp)
target_link_libraries(jetddp INTERFACE jetddp_core jetddp_urdf jetddp_view jetddp_nlopt
  jetddp_problems)

# --- compiled solvers: the DDP solvers of the built-in problems' models, compiled once for the
# tests, benchmarks and examples instead of in each of their translation units (a test file
# with DdpSolver<CartPoleModel> compiles in 8 s instead of 34 s): a target linking
# jetddp_compiled_solvers sees them declared `extern template` (JETDDP_COMPILED_SOLVERS, in the
# problems' headers). The program and the Python module keep instantiating them in their own
# problem files (app/problems/): with FMA contraction the compiler's inlining, and so the last
# bits of a solve, depend on the translation unit, and their results stay bitwise those of
# earlier releases (scripts/solve_fingerprints.py). Not installed: a consumer's objects may be
# built with other flags, so it instantiates what it uses.
add_library(jetddp_solver_instances STATIC
  problems/instances/cart_pole.cpp
  problems/instances/pendulum.cpp
  problems/instances/double_integrator.cpp
  problems/instances/satellite.cpp
  problems/instances/quadrotor.cpp
  problems/instances/tree_38.cpp
  problems/instances/tree_10.cpp)
target_link_libraries(jetddp_solver_instances PUBLIC jetddp_problems
  PRIVATE jetddp_warnings)
target_compile_definitions(jetddp_solver_instances PRIVATE JETDDP_COMPILED_SOLVERS)
add_library(jetddp_compiled_solvers INTERFACE)
target_compile_definitions(jetddp_compiled_solvers INTERFACE JETDDP_COMPILED_SOLVERS)
target_link_libraries(jetddp_compiled_solvers INTERFACE jetddp_solver_instances)

# The Python module links these libraries into a shared object.
set_target_properties(jetddp_core jetddp_urdf jetddp_view jetddp_solver_instances PROPERTIES
  POSITION_INDEPENDENT_CODE ON)

add_subdirectory(app)

# The API reference (Doxygen, Debian doxygen; scripts/setup --docs): `cmake --build build
# --target docs` writes build/docs/html, failing on a warning not in docs/api/undocumented.txt;
# found before tests/ is added, which tests it (docs.api_reference).
find_program(JETDDP_DOXYGEN doxygen)
find_program(JETDDP_DOC_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
configure_file(docs/api/Doxyfile.in ${PROJECT_BINARY_DIR}/docs/Doxyfile @ONLY)
if(JETDDP_DOXYGEN)
  add_custom_target(docs COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_api_docs ${PROJECT_BINARY_DIR}
    COMMENT "API reference in ${PROJECT_BINARY_DIR}/docs/html" VERBATIM)
endif()

if(JETDDP_BUILD_EXAMPLES OR JETDDP_BUILD_TESTS)
  enable_testing()
endif()
if(JETDDP_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(JETDDP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(JETDDP_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(JETDDP_BUILD_TESTS OR JETDDP_FUZZ)
  add_subdirectory(fuzz)
endif()
if(JETDDP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# What the README's first command builds (scripts/setup): the program and, when it is built,
# the Python module with its libraries; nothing for the tests.
add_custom_target(jetddp_first)
add_dependencies(jetddp_first jetddp_cli)
if(JETDDP_BUILD_PYTHON)
  add_dependencies(jetddp_first _jetddp)
endif()

# --- install: headers, data, libraries, the program, the package files ---
install(DIRECTORY core autodiff losses models costs constraints solvers problems io view app
  DESTINATION ${JETDDP_INSTALL_INCLUDE_DIR} FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_BINARY_DIR}/generated/core/version.hpp
  DESTINATION ${JETDDP_INSTALL_INCLUDE_DIR}/core)
# A user's own Python model module (find_package(jetddp COMPONENTS python)).
install(FILES python/jetddp_python.hpp python/problem_handle.hpp
  DESTINATION ${JETDDP_INSTALL_INCLUDE_DIR}/python)
install(FILES cmake/jetddpPython.cmake DESTINATION ${JETDDP_INSTALL_CMAKE_DIR})
install(DIRECTORY data/ DESTINATION ${JETDDP_INSTALL_DATA_DIR})
install(TARGETS jetddp_core jetddp_urdf jetddp_view jetddp_nlopt jetddp_problems jetddp jetddp_app_parsers
  jetddp_program jetddp_commands
  EXPORT jetddpTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS jetddp_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT jetddpTargets NAMESPACE jetddp:: DESTINATION ${JETDDP_INSTALL_CMAKE_DIR})
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/jetddpConfig.cmake.in
  ${PROJECT_BINARY_DIR}/jetddpConfig.cmake INSTALL_DESTINATION ${JETDDP_INSTALL_CMAKE_DIR}
  PATH_VARS JETDDP_INSTALL_DATA_DIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/jetddpConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/jetddpConfig.cmake ${PROJECT_BINARY_DIR}/jetddpConfigVersion.cmake
  DESTINATION ${JETDDP_INSTALL_CMAKE_DIR})
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR} RENAME copyright)
install(FILES README.md CHANGELOG.md CITATION.cff DESTINATION ${CMAKE_INSTALL_DOCDIR})

# --- a Debian package of the whole install: `cpack -G DEB` in the build directory gives
# jetddp_<version>_<arch>.deb, installed under /usr (scripts/test_deb installs it with apt and
# runs it). Its run-time libraries (NLopt, urdfdom, TinyXML, OpenMP) are found by
# dpkg-shlibdeps; what building against the headers needs is recommended.
set(CPACK_PACKAGE_NAME jetddp)
set(CPACK_PACKAGE_VENDOR "JetDDP developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "sparsity-inducing optimal control by DDP, differentiated with Ceres Jets")
set(CPACK_PACKAGE_DESCRIPTION "The method of Dinev, Merkt et al., Sparsity-Inducing Optimal \
Control via Differential Dynamic Programming (ICRA 2021): the program jetddp, the C++ headers and \
libraries, the Python package jetddp, and the reference problems' data.")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "JetDDP developers")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
if(JETDDP_BUILD_PYTHON)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "${JETDDP_PYTHON_DEPENDS}")  # the module's interpreter
endif()
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "cmake, g++, libeigen3-dev, libceres-dev, libnlopt-cxx-dev, \
liburdfdom-dev, libtinyxml-dev, pybind11-dev, python3-dev, python3-matplotlib")
include(CPack)
