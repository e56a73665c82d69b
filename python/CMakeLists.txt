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
# For the Debian package's dependency on this interpreter version (../CMakeLists.txt).
math(EXPR _next_minor "${Python_VERSION_MINOR} + 1")
set(JETDDP_PYTHON_DEPENDS
  "python3 (>= ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}), python3 (<< ${Python_VERSION_MAJOR}.${_next_minor}), python3-numpy, python3-matplotlib"
  PARENT_SCOPE)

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
endfunction()

jetddp_add_python_module(_jetddp module.cpp)
target_link_libraries(_jetddp PRIVATE jetddp_builtin_problems jetddp_commands)
set_target_properties(_jetddp PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${JETDDP_PYTHON_DIR}/jetddp)

# The package's Python files, and the run-folder figure (scripts/plot_run.py) that
# jetddp.plot draws, copied at every build.
set(JETDDP_PYTHON_FILES __init__.py problems.py result.py tables.py grid.py path.py plotting.py
  compare.py mpc.py __init__.pyi py.typed)
set(copies)
foreach(file ${JETDDP_PYTHON_FILES})
  list(APPEND copies COMMAND ${CMAKE_COMMAND} -E copy_if_different
    ${CMAKE_CURRENT_SOURCE_DIR}/jetddp/${file} ${JETDDP_PYTHON_DIR}/jetddp/${file})
endforeach()
add_custom_target(jetddp_python_files ALL ${copies}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${PROJECT_SOURCE_DIR}/scripts/plot_run.py
    ${JETDDP_PYTHON_DIR}/jetddp/plot_run.py
  # With PYTHONPATH=<build>/python, another interpreter of this version finds numpy even when
  # it is imported before jetddp (python/sitecustomize.py).
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/sitecustomize.py
    ${JETDDP_PYTHON_DIR}/sitecustomize.py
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
# The start-up hook beside the package: PYTHONPATH=<prefix>/.../dist-packages gives another
# interpreter of this version numpy even when imported first (Debian's own interpreter runs its
# own sitecustomize, which comes first on its path: this one is then inert).
install(FILES sitecustomize.py DESTINATION ${JETDDP_PYTHON_INSTALL_DIR})
# The figure command, `jetddp-plot DIR` (scripts/plot_run.py as jetddp.plot_run) with the
# interpreter the module was built for: build/jetddp-plot runs this tree's package, the
# installed one the package of its own prefix.
set(_plot_head
  "#!/bin/sh\n"
  "# jetddp-plot RUN_FOLDER [-o FILE.png]: the figure of a run folder (jetddp solve --out DIR,\n"
  "# jetddp mpc --out DIR, jetddp path --out DIR), as python3 -m jetddp.plot_run draws it.\n")
file(WRITE ${PROJECT_BINARY_DIR}/jetddp-plot ${_plot_head}
  "PYTHONPATH=\"${JETDDP_PYTHON_DIR}\${PYTHONPATH:+:$PYTHONPATH}\" \\\n"
  "  exec ${Python_EXECUTABLE} -m jetddp.plot_run \"$@\"\n")
file(CHMOD ${PROJECT_BINARY_DIR}/jetddp-plot PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE
  GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
file(WRITE ${PROJECT_BINARY_DIR}/install/jetddp-plot ${_plot_head}
  "here=$(dirname \"$(readlink -f \"$0\")\")\n"
  "PYTHONPATH=\"$here/../${JETDDP_PYTHON_INSTALL_DIR}\${PYTHONPATH:+:$PYTHONPATH}\" \\\n"
  "  exec ${Python_EXECUTABLE} -m jetddp.plot_run \"$@\"\n")
install(PROGRAMS ${PROJECT_BINARY_DIR}/install/jetddp-plot DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${JETDDP_PYTHON_DIR}/jetddp/ DESTINATION ${JETDDP_PYTHON_INSTALL_DIR}/jetddp
  FILES_MATCHING PATTERN "*.py" PATTERN "*.pyi" PATTERN "py.typed" PATTERN "__pycache__" EXCLUDE)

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
