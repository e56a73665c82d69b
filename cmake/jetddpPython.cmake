# jetddp_add_python_model(target source...): a pybind11 module exposing one's own problem
# entries to the installed Python package jetddp (jetddp/python/jetddp_python.hpp), linked with
# jetddp::program. Included by find_package(jetddp COMPONENTS python).
#
#   find_package(jetddp 0.2 REQUIRED COMPONENTS python)
#   jetddp_add_python_model(my_models my_models.cpp)     # -> my_models.cpython-311-....so
#
# Debian's interpreter by default, as the package's own module is built for it.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)

function(jetddp_add_python_model target)
  pybind11_add_module(${target} NO_EXTRAS ${ARGN})
  target_link_libraries(${target} PRIVATE jetddp::program)
endfunction()
