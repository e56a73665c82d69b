# The Python package jetddp: the compiled module _jetddp (pybind11) beside the package's Python
# files, assembled in <build>/python/jetddp so that PYTHONPATH=<build>/python imports it, and
# installed to JETDDP_PYTHON_INSTALL_DIR (under the prefix).
#
# Debian's interpreter by default: numpy, Dask and pytest are Debian packages for it, while an
# interpreter found earlier on PATH (pyenv, a virtualenv) may have none. -DPython_EXECUTABLE=...
# picks another.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)

set(JETDDP_PYTHON_INSTALL_DIR
  ${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages
  CACHE STRING "Where cmake --install puts the package jetddp (relative: under the prefix)")
set(JETDDP_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)

# A pybind11 module built like JetDDP's own objects (same flags: Jet layouts and the shared
# ProblemHandle type must match) and linked with the program's libraries.
function(jetddp_add_python_module target)
  # NO_EXTRAS: no link-time optimisation (the objects linked in are built without it).
  pybind11_add_module(${target} NO_EXTRAS ${ARGN})
  target_link_libraries(${target} PRIVATE jetddp_program jetddp_warnings)
  target_compile_definitions(${target} PRIVATE JETDDP_VERSION="${PROJECT_VERSION}")
endfunction()

jetddp_add_python_module(_jetddp module.cpp)
target_link_libraries(_jetddp PRIVATE jetddp_builtin_problems)
set_target_properties(_jetddp PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${JETDDP_PYTHON_DIR}/jetddp)

# The package's Python files, and the run-folder figure (scripts/plot_run.py) that
# jetddp.plot draws, copied at every build.
set(JETDDP_PYTHON_FILES __init__.py problems.py result.py tables.py grid.py path.py plotting.py)
set(copies)
foreach(file ${JETDDP_PYTHON_FILES})
  list(APPEND copies COMMAND ${CMAKE_COMMAND} -E copy_if_different
    ${CMAKE_CURRENT_SOURCE_DIR}/jetddp/${file} ${JETDDP_PYTHON_DIR}/jetddp/${file})
endforeach()
add_custom_target(jetddp_python_files ALL ${copies}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${PROJECT_SOURCE_DIR}/scripts/plot_run.py
    ${JETDDP_PYTHON_DIR}/jetddp/plot_run.py
  COMMENT "Python package jetddp in ${JETDDP_PYTHON_DIR}")
add_dependencies(_jetddp jetddp_python_files)

# The interpreter the module is built for and its package folders: another interpreter of
# the same version without numpy (pyenv's python3 first on PATH) borrows them on import.
execute_process(COMMAND ${Python_EXECUTABLE} -c
  "import site; print(repr([p for p in site.getsitepackages()]))"
  OUTPUT_VARIABLE JETDDP_PYTHON_SITE_PACKAGES OUTPUT_STRIP_TRAILING_WHITESPACE)
file(WRITE ${JETDDP_PYTHON_DIR}/jetddp/_build.py
  "# Written by CMake (python/CMakeLists.txt): the interpreter this package was built for.\n"
  "PYTHON_EXECUTABLE = \"${Python_EXECUTABLE}\"\n"
  "PYTHON_VERSION = (${Python_VERSION_MAJOR}, ${Python_VERSION_MINOR})\n"
  "SITE_PACKAGES = ${JETDDP_PYTHON_SITE_PACKAGES}\n")

# The example of a user's own model as a module (examples/python_model, which also builds it
# against an installed JetDDP).
jetddp_add_python_module(jetddp_boat ${PROJECT_SOURCE_DIR}/examples/python_model/boat_module.cpp)
set_target_properties(jetddp_boat PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${JETDDP_PYTHON_DIR})

install(TARGETS _jetddp LIBRARY DESTINATION ${JETDDP_PYTHON_INSTALL_DIR}/jetddp)
install(DIRECTORY ${JETDDP_PYTHON_DIR}/jetddp/ DESTINATION ${JETDDP_PYTHON_INSTALL_DIR}/jetddp
  FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)

if(JETDDP_BUILD_TESTS)
  # pytest (Debian python3-pytest), one CTest test per file of tests/python.
  file(GLOB python_tests ${PROJECT_SOURCE_DIR}/tests/python/test_*.py)
  foreach(test_file ${python_tests})
    get_filename_component(name ${test_file} NAME_WE)
    add_test(NAME python.${name}
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
      WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
    set_tests_properties(python.${name} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${JETDDP_PYTHON_DIR};JETDDP_CLI=$<TARGET_FILE:jetddp_cli>;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
