# A project of its own that uses an installed JetDDP:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<jetddp prefix>
#   cmake --build build-consumer && build-consumer/slider_solve OUTDIR
# It writes a new model (slider.cpp) against jetddp::core only: no urdfdom, no NLopt.
cmake_minimum_required(VERSION 3.16...3.25)
project(jetddp_consumer LANGUAGES CXX)

find_package(jetddp 0.2 REQUIRED)

add_executable(slider_solve slider.cpp)
target_link_libraries(slider_solve PRIVATE jetddp::core)
