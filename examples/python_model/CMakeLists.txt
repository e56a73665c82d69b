# A user's own model as a Python module, built against an installed JetDDP:
#   cmake -S examples/python_model -B build-model -DCMAKE_PREFIX_PATH=<jetddp prefix>
#   cmake --build build-model
#   PYTHONPATH=<prefix>/lib/python3.11/dist-packages:build-model python3 -c \
#     "import jetddp, jetddp_boat; print(jetddp.solve(jetddp_boat.boat()))"
# (JetDDP's own build compiles the same file, python/CMakeLists.txt.)
cmake_minimum_required(VERSION 3.16...3.25)
project(jetddp_python_model LANGUAGES CXX)

find_package(jetddp 0.2 REQUIRED COMPONENTS python)
jetddp_add_python_model(jetddp_boat boat_module.cpp)
